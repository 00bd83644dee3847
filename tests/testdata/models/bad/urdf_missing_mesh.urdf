<?xml version="1.0"?>
<robot name="bad">
  <link name="a">
    <inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1"/></inertial>
    <collision><geometry><mesh filename="package://pkg/meshes/absent.stl"/></geometry></collision>
  </link>
</robot>

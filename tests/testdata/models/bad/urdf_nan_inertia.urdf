<?xml version="1.0"?>
<robot name="bad">
  <link name="a">
    <inertial><mass value="1"/><inertia ixx="nan" iyy="1" izz="1"/></inertial>
  </link>
</robot>

<?xml version="1.0"?>
<scene>
  <thing/>
</scene>

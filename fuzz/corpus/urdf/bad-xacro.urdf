<?xml version="1.0"?>
<!-- A xacro file given as URDF. -->
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="length" value="0.3"/>
  <link name="base"/>
</robot>

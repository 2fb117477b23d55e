<?xml version="1.0"?>
<!-- Malformed XML: the <link> on line 4 is never closed. -->
<robot name="malformed">
  <link name="base">
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
</robot>

<?xml version="1.0"?>
<!-- Two root links: nothing connects 'tool' to the tree of 'base'. -->
<robot name="two_roots">
  <link name="base"/>
  <link name="arm"/>
  <link name="tool"/>
  <joint name="j1" type="fixed">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>

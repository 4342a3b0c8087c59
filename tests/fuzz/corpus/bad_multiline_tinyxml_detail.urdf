<robot name="r">
  <link name="a"/>
  <?x
  <link name="b"/>
  ?>
</robot>

<?xml version="1.0"?>
<!-- Mesh file names of every kind, for the path-resolution tests (urdf_package_path_test.cc). -->
<robot name="mesh_paths">
  <link name="base">
    <visual name="relative">
      <geometry><mesh filename="meshes/body.obj"/></geometry>
    </visual>
    <visual name="package_in_search_dir">
      <geometry><mesh filename="package://gripper_pkg/meshes/finger.obj" scale="2 2 2"/></geometry>
    </visual>
    <visual name="package_is_own_folder">
      <geometry><mesh filename="package://robot_dir/meshes/body.obj"/></geometry>
    </visual>
    <visual name="package_case_differs">
      <geometry><mesh filename="package://casedpackage/meshes/plate.obj"/></geometry>
    </visual>
    <visual name="missing">
      <geometry><mesh filename="meshes/no_such_file.obj"/></geometry>
    </visual>
  </link>
</robot>

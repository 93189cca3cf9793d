<?xml version="1.0"?>
<!-- terrace quadruped: an ANYmal-class robot (trunk 0.6 x 0.3 x 0.2 m, 38.8 kg,
     thigh and shank 0.3 m, sphere feet r = 0.03 m, 80 N m drives).
     Collision shapes: the trunk box, the feet, and thigh / knee / shank shapes
     that only touch the terrain when something went wrong (criteria count them).
     Joint zero = legs straight down. Positive HFE swings the foot backwards,
     KFE is negative with the knee bent (knee behind the hip-foot line).
     Inertias: solid box for the trunk, solid cylinders for the limbs. -->
<robot name="terrace_quadruped">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="22.0"/>
      <inertia ixx="0.2383" ixy="0" ixz="0" iyy="0.7333" iyz="0" izz="0.8250"/>
    </inertial>
    <collision name="trunk">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.6 0.3 0.2"/></geometry>
    </collision>
  </link>
  <link name="imu_link"/>
  <joint name="imu_joint" type="fixed">
    <parent link="base"/><child link="imu_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- LF leg -->
  <link name="LF_HIP">
    <inertial>
      <origin xyz="0 0.045 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.0020" ixy="0" ixz="0" iyy="0.0020" iyz="0" izz="0.0020"/>
    </inertial>
  </link>
  <joint name="LF_HAA" type="revolute">
    <parent link="base"/><child link="LF_HIP"/>
    <origin xyz="0.28 0.10 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="80" velocity="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="LF_THIGH">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.0158" ixy="0" ixz="0" iyy="0.0158" iyz="0" izz="0.0016"/>
    </inertial>
    <collision name="LF_thigh">
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="LF_HFE" type="revolute">
    <parent link="LF_HIP"/><child link="LF_THIGH"/>
    <origin xyz="0 0.09 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="2.0" effort="80" velocity="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="LF_SHANK">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0046" ixy="0" ixz="0" iyy="0.0046" iyz="0" izz="0.0002"/>
    </inertial>
    <collision name="LF_knee">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
    <collision name="LF_shank">
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="LF_KFE" type="revolute">
    <parent link="LF_THIGH"/><child link="LF_SHANK"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.05" effort="80" velocity="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="LF_FOOT">
    <collision name="LF_foot">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="LF_FOOT_JOINT" type="fixed">
    <parent link="LF_SHANK"/><child link="LF_FOOT"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
  </joint>
  <!-- RF leg -->
  <link name="RF_HIP">
    <inertial>
      <origin xyz="0 -0.045 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.0020" ixy="0" ixz="0" iyy="0.0020" iyz="0" izz="0.0020"/>
    </inertial>
  </link>
  <joint name="RF_HAA" type="revolute">
    <parent link="base"/><child link="RF_HIP"/>
    <origin xyz="0.28 -0.10 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="80" velocity="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="RF_THIGH">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.0158" ixy="0" ixz="0" iyy="0.0158" iyz="0" izz="0.0016"/>
    </inertial>
    <collision name="RF_thigh">
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="RF_HFE" type="revolute">
    <parent link="RF_HIP"/><child link="RF_THIGH"/>
    <origin xyz="0 -0.09 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="2.0" effort="80" velocity="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="RF_SHANK">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0046" ixy="0" ixz="0" iyy="0.0046" iyz="0" izz="0.0002"/>
    </inertial>
    <collision name="RF_knee">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
    <collision name="RF_shank">
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="RF_KFE" type="revolute">
    <parent link="RF_THIGH"/><child link="RF_SHANK"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.05" effort="80" velocity="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="RF_FOOT">
    <collision name="RF_foot">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="RF_FOOT_JOINT" type="fixed">
    <parent link="RF_SHANK"/><child link="RF_FOOT"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
  </joint>
  <!-- LH leg -->
  <link name="LH_HIP">
    <inertial>
      <origin xyz="0 0.045 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.0020" ixy="0" ixz="0" iyy="0.0020" iyz="0" izz="0.0020"/>
    </inertial>
  </link>
  <joint name="LH_HAA" type="revolute">
    <parent link="base"/><child link="LH_HIP"/>
    <origin xyz="-0.28 0.10 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="80" velocity="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="LH_THIGH">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.0158" ixy="0" ixz="0" iyy="0.0158" iyz="0" izz="0.0016"/>
    </inertial>
    <collision name="LH_thigh">
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="LH_HFE" type="revolute">
    <parent link="LH_HIP"/><child link="LH_THIGH"/>
    <origin xyz="0 0.09 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="2.0" effort="80" velocity="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="LH_SHANK">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0046" ixy="0" ixz="0" iyy="0.0046" iyz="0" izz="0.0002"/>
    </inertial>
    <collision name="LH_knee">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
    <collision name="LH_shank">
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="LH_KFE" type="revolute">
    <parent link="LH_THIGH"/><child link="LH_SHANK"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.05" effort="80" velocity="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="LH_FOOT">
    <collision name="LH_foot">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="LH_FOOT_JOINT" type="fixed">
    <parent link="LH_SHANK"/><child link="LH_FOOT"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
  </joint>
  <!-- RH leg -->
  <link name="RH_HIP">
    <inertial>
      <origin xyz="0 -0.045 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.0020" ixy="0" ixz="0" iyy="0.0020" iyz="0" izz="0.0020"/>
    </inertial>
  </link>
  <joint name="RH_HAA" type="revolute">
    <parent link="base"/><child link="RH_HIP"/>
    <origin xyz="-0.28 -0.10 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="80" velocity="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="RH_THIGH">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.0158" ixy="0" ixz="0" iyy="0.0158" iyz="0" izz="0.0016"/>
    </inertial>
    <collision name="RH_thigh">
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="RH_HFE" type="revolute">
    <parent link="RH_HIP"/><child link="RH_THIGH"/>
    <origin xyz="0 -0.09 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="2.0" effort="80" velocity="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="RH_SHANK">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0046" ixy="0" ixz="0" iyy="0.0046" iyz="0" izz="0.0002"/>
    </inertial>
    <collision name="RH_knee">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
    <collision name="RH_shank">
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="RH_KFE" type="revolute">
    <parent link="RH_THIGH"/><child link="RH_SHANK"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.05" effort="80" velocity="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="RH_FOOT">
    <collision name="RH_foot">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="RH_FOOT_JOINT" type="fixed">
    <parent link="RH_SHANK"/><child link="RH_FOOT"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
  </joint>
</robot>

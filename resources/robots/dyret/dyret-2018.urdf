<?xml version="1.0"?>
<!--
  DyRET as it was until September 2019 (revision dyret-2018, papers P1-P3): three MX-64AT per
  leg. The same robot as dyret.urdf (every modelling choice below is that file's) but for the
  femur and knee servos and their brackets: MX-64AT 0.1295 kg (box 50 x 40.2 x 61.1 mm) on
  FR05-H101 0.016 kg, against dyret.urdf's MX-106T 0.158 kg on FR08-H101 0.018 kg, so each leg
  weighs 1.0655 kg and the robot 4.942 kg. The MX-64AT's mass is the xacro's own (its coxa
  servo). Joint limits and efforts are left as in dyret.urdf: the simulation takes each servo's
  torque from the revision's servo model, not from the URDF. The masses listed below, and
  the centre of mass, are dyret.urdf's; here it stands 0.4 mm higher.
  DyRET (Dynamic Robot for Embodied Testing), University of Oslo: a mammal-style quadruped whose
  femur and tibia are telescopic. Written for DyRET Workbench from the published facts of the
  robot; units are SI (m, kg, rad), frame: x lateral (+ right), y forward, z up.

  Modelling choices:
  * Link lengths are the gait controller's (dimensions.h): coxa roll axis to femur pitch axis
    72 mm, femur pitch axis to knee axis 185 mm, knee axis to the sole of the foot 255 mm, all at
    zero extension. The robot's older Gazebo description measured 177.4 / 239.1 mm; the real robot
    ran the controller's numbers, so model, inverse kinematics and simulation all use these.
  * The 255 mm tibia ends at the sole: the centre of the 14.2 mm foot sphere sits one radius above
    it (240.8 mm below the knee), so a foot target at the ground height touches the ground.
  * Extensions are prismatic joints along the leg (axis -z of the link, positive = longer):
    femur ext0 0..50 mm (hardware range; the old Gazebo model had 25 mm), tibia ext1 0..95 mm.
    Velocity 1 mm/s, as the real actuators (about 90 s for the longest change).
  * Revolute joints: coxa roll about the body's long axis (y), femur and tibia pitch about -x, so
    positive angles move the foot towards -x (coxa) and backwards, -y (femur, tibia), matching the
    controller's kinematics. Limits +-1.57 rad. Coxa MX-64AT (6.0 N m, 6.597 rad/s), femur and tibia
    MX-106 (10.0 N m, 5.76 rad/s). Damping 0.0952, friction 0.1, as the robot's Gazebo model.
  * Hip (coxa axis) positions are those of the robot's Gazebo description (about 228 x 445 mm,
    slightly asymmetric as hand-tuned on the robot).
  * Masses and their places are the robot's Gazebo xacro's (tonnesfn/dyret_simulation,
    dyret_description/urdf, its inertials of 2018-04-26): MX-64AT 0.1295, FR05-H101 0.016,
    MX-106T 0.158 x2, FR08-H101 0.018 x2, extension motor with chain 0.185 x2, femur tubes 0.078 +
    0.020, tibia tubes 0.099 + 0.037, foot cylinder 0.007, foot sphere 0.018 kg: 1.1265 kg per
    leg, 5.186 kg in all. Each part sits on the link that carries it in the xacro: the coxa servo
    is fixed to the body (<leg>_coxa_servo), the femur servo, upper extension motor and inner
    femur tube turn with the femur, the outer femur tube and the knee servo slide with the femur
    extension, and so on. A part's distance along its segment is the xacro's, scaled from the
    xacro's 177.4 / 239.1 mm to this file's 185 / 255 mm. The extension motors sit 42 mm (femur)
    and 48 mm (tibia) inboard of the leg's axis, as in the xacro; offsets of 2-4 mm are left out.
    Standing at zero extension, the centre of mass is 205.4 mm below the plate's centre (198.7
    below its underside; the xacro: 199.4) and 354.7 mm above the soles.
    Each link's inertia combines its parts as solid boxes and cylinders about their own centres
    (the servos too, as boxes of their size rather than their datasheets' inertias). The
    femur's and tibia's products of inertia (from the inboard motors) are written here; the
    physics engines take the diagonal (engine/sim/rigid_bodies.cpp).
  * Shapes are primitives (boxes, cylinders, spheres); no meshes.
-->
<robot name="dyret">
  <material name="carbon"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="board"><color rgba="0.10 0.45 0.20 1"/></material>
  <material name="servo"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="aluminium"><color rgba="0.75 0.76 0.78 1"/></material>
  <material name="tube"><color rgba="0.85 0.55 0.15 1"/></material>
  <material name="foot"><color rgba="0.10 0.10 0.10 1"/></material>
  <material name="imu"><color rgba="0.90 0.45 0.10 1"/></material>

  <!-- Body: carbon-fibre plate 259 x 475 x 13.5 mm, actuator board below, Xsens IMU on top. -->
  <link name="main_body_chassis">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.517"/>
      <inertia ixx="9.7285e-03" ixy="0" ixz="0" iyy="2.8979e-03" iyz="0" izz="1.2611e-02"/>
    </inertial>
    <visual><geometry><box size="0.259 0.475 0.0135"/></geometry><material name="carbon"/></visual>
    <collision><geometry><box size="0.259 0.475 0.0135"/></geometry></collision>
  </link>
  <joint name="main_body_board_joint" type="fixed">
    <parent link="main_body_chassis"/><child link="main_body_board"/>
    <origin xyz="0 0 -0.01425"/>
  </joint>
  <link name="main_body_board">
    <inertial>
      <mass value="0.111"/>
      <inertia ixx="9.0918e-05" ixy="0" ixz="0" iyy="3.1089e-05" iyz="0" izz="1.1785e-04"/>
    </inertial>
    <visual><geometry><box size="0.056 0.098 0.015"/></geometry><material name="board"/></visual>
  </link>
  <joint name="imu_joint" type="fixed">
    <parent link="main_body_chassis"/><child link="imu_link"/>
    <origin xyz="0 0 0.0185"/>
  </joint>
  <link name="imu_link">
    <inertial>
      <mass value="0.052"/>
      <inertia ixx="1.0037e-05" ixy="0" ixz="0" iyy="1.6472e-05" iyz="0" izz="2.1723e-05"/>
    </inertial>
    <visual><geometry><box size="0.057 0.042 0.0235"/></geometry><material name="imu"/></visual>
  </link>

  <!-- ===================== leg FL ===================== -->
  <!-- The coxa servo (MX-64AT) is fixed to the body; its horn turns the coxa. -->
  <joint name="fl_coxa_servo_joint" type="fixed">
    <parent link="main_body_chassis"/><child link="fl_coxa_servo"/>
    <origin xyz="-0.1115 0.2214 -0.0481"/>
  </joint>
  <link name="fl_coxa_servo">
    <inertial>
      <origin xyz="0 0 0.01755"/>
      <mass value="0.1295"/>
      <inertia ixx="5.7727e-05" ixy="0" ixz="0" iyy="6.7267e-05" iyz="0" izz="4.4419e-05"/>
    </inertial>
  </link>
  <joint name="fl_joint0" type="revolute">
    <parent link="main_body_chassis"/><child link="fl_coxa"/>
    <origin xyz="-0.1115 0.2214 -0.0481"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" effort="6.0" velocity="6.597"/>
    <dynamics damping="0.0952" friction="0.1"/>
  </joint>
  <link name="fl_coxa">
    <inertial>
      <origin xyz="0 0 -0.03595"/>
      <mass value="0.032"/>
      <inertia ixx="1.5166e-05" ixy="0" ixz="0" iyy="1.9198e-05" iyz="0" izz="9.8400e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.030"/><geometry><box size="0.041 0.061 0.050"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.030"/><geometry><box size="0.041 0.061 0.050"/></geometry></collision>
  </link>
  <joint name="fl_joint1" type="revolute">
    <parent link="fl_coxa"/><child link="fl_femur"/>
    <origin xyz="0 0 -0.072"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.57" upper="1.57" effort="10.0" velocity="5.76"/>
    <dynamics damping="0.0952" friction="0.1"/>
  </joint>
  <link name="fl_femur">
    <inertial>
      <origin xyz="0.0198 0 -0.04702"/>
      <mass value="0.3925"/>
      <inertia ixx="4.5341e-04" ixy="0" ixz="5.6813e-05" iyy="6.5657e-04" iyz="0" izz="2.8822e-04"/>
    </inertial>
    <visual><origin xyz="0 0 -0.012"/><geometry><box size="0.046 0.040 0.065"/></geometry><material name="servo"/></visual>
    <visual><origin xyz="0 0 -0.105"/><geometry><cylinder radius="0.013" length="0.150"/></geometry><material name="aluminium"/></visual>
    <visual><origin xyz="0 0.030 -0.085"/><geometry><box size="0.035 0.030 0.070"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.105"/><geometry><cylinder radius="0.013" length="0.150"/></geometry></collision>
  </link>
  <joint name="fl_ext0" type="prismatic">
    <parent link="fl_femur"/><child link="fl_femur_inner"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.050" effort="100" velocity="0.001"/>
    <dynamics damping="1.0" friction="80"/>
  </joint>
  <link name="fl_femur_inner">
    <inertial>
      <origin xyz="0 0 -0.15812"/>
      <mass value="0.1495"/>
      <inertia ixx="1.2731e-04" ixy="0" ixz="0" iyy="1.3927e-04" iyz="0" izz="4.8336e-05"/>
    </inertial>
    <visual><origin xyz="0 0 -0.135"/><geometry><cylinder radius="0.010" length="0.100"/></geometry><material name="tube"/></visual>
    <visual><origin xyz="0 0 -0.185"/><geometry><box size="0.046 0.040 0.065"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.185"/><geometry><box size="0.046 0.040 0.065"/></geometry></collision>
  </link>
  <joint name="fl_joint2" type="revolute">
    <parent link="fl_femur_inner"/><child link="fl_tibia"/>
    <origin xyz="0 0 -0.185"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.57" upper="1.57" effort="10.0" velocity="5.76"/>
    <dynamics damping="0.0952" friction="0.1"/>
  </joint>
  <link name="fl_tibia">
    <inertial>
      <origin xyz="0.0296 0 -0.06056"/>
      <mass value="0.3"/>
      <inertia ixx="8.4265e-04" ixy="0" ixz="-2.3380e-04" iyy="1.0311e-03" iyz="0" izz="2.4177e-04"/>
    </inertial>
    <visual><origin xyz="0 0 -0.115"/><geometry><cylinder radius="0.013" length="0.170"/></geometry><material name="aluminium"/></visual>
    <visual><origin xyz="0 0.030 -0.070"/><geometry><box size="0.035 0.030 0.070"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.115"/><geometry><cylinder radius="0.013" length="0.170"/></geometry></collision>
  </link>
  <joint name="fl_ext1" type="prismatic">
    <parent link="fl_tibia"/><child link="fl_tibia_inner"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.095" effort="100" velocity="0.001"/>
    <dynamics damping="1.0" friction="70"/>
  </joint>
  <link name="fl_tibia_inner">
    <inertial>
      <origin xyz="0 0 -0.14636"/>
      <mass value="0.044"/>
      <inertia ixx="8.1260e-05" ixy="0" ixz="0" iyy="8.5735e-05" iyz="0" izz="7.9331e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.170"/><geometry><cylinder radius="0.010" length="0.120"/></geometry><material name="tube"/></visual>
    <visual><origin xyz="0 0 -0.223"/><geometry><cylinder radius="0.014" length="0.0355"/></geometry><material name="foot"/></visual>
  </link>
  <joint name="fl_foot_joint" type="fixed">
    <parent link="fl_tibia_inner"/><child link="fl_foot"/>
    <origin xyz="0 0 -0.2408"/>
  </joint>
  <link name="fl_foot">
    <inertial>
      <mass value="0.018"/>
      <inertia ixx="1.4518e-06" ixy="0" ixz="0" iyy="1.4518e-06" iyz="0" izz="1.4518e-06"/>
    </inertial>
    <visual><geometry><sphere radius="0.0142"/></geometry><material name="foot"/></visual>
    <collision><geometry><sphere radius="0.0142"/></geometry></collision>
  </link>

  <!-- ===================== leg FR ===================== -->
  <!-- The coxa servo (MX-64AT) is fixed to the body; its horn turns the coxa. -->
  <joint name="fr_coxa_servo_joint" type="fixed">
    <parent link="main_body_chassis"/><child link="fr_coxa_servo"/>
    <origin xyz="0.1165 0.2199 -0.0481"/>
  </joint>
  <link name="fr_coxa_servo">
    <inertial>
      <origin xyz="0 0 0.01755"/>
      <mass value="0.1295"/>
      <inertia ixx="5.7727e-05" ixy="0" ixz="0" iyy="6.7267e-05" iyz="0" izz="4.4419e-05"/>
    </inertial>
  </link>
  <joint name="fr_joint0" type="revolute">
    <parent link="main_body_chassis"/><child link="fr_coxa"/>
    <origin xyz="0.1165 0.2199 -0.0481"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" effort="6.0" velocity="6.597"/>
    <dynamics damping="0.0952" friction="0.1"/>
  </joint>
  <link name="fr_coxa">
    <inertial>
      <origin xyz="0 0 -0.03595"/>
      <mass value="0.032"/>
      <inertia ixx="1.5166e-05" ixy="0" ixz="0" iyy="1.9198e-05" iyz="0" izz="9.8400e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.030"/><geometry><box size="0.041 0.061 0.050"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.030"/><geometry><box size="0.041 0.061 0.050"/></geometry></collision>
  </link>
  <joint name="fr_joint1" type="revolute">
    <parent link="fr_coxa"/><child link="fr_femur"/>
    <origin xyz="0 0 -0.072"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.57" upper="1.57" effort="10.0" velocity="5.76"/>
    <dynamics damping="0.0952" friction="0.1"/>
  </joint>
  <link name="fr_femur">
    <inertial>
      <origin xyz="-0.0198 0 -0.04702"/>
      <mass value="0.3925"/>
      <inertia ixx="4.5341e-04" ixy="0" ixz="-5.6813e-05" iyy="6.5657e-04" iyz="0" izz="2.8822e-04"/>
    </inertial>
    <visual><origin xyz="0 0 -0.012"/><geometry><box size="0.046 0.040 0.065"/></geometry><material name="servo"/></visual>
    <visual><origin xyz="0 0 -0.105"/><geometry><cylinder radius="0.013" length="0.150"/></geometry><material name="aluminium"/></visual>
    <visual><origin xyz="0 0.030 -0.085"/><geometry><box size="0.035 0.030 0.070"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.105"/><geometry><cylinder radius="0.013" length="0.150"/></geometry></collision>
  </link>
  <joint name="fr_ext0" type="prismatic">
    <parent link="fr_femur"/><child link="fr_femur_inner"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.050" effort="100" velocity="0.001"/>
    <dynamics damping="1.0" friction="80"/>
  </joint>
  <link name="fr_femur_inner">
    <inertial>
      <origin xyz="0 0 -0.15812"/>
      <mass value="0.1495"/>
      <inertia ixx="1.2731e-04" ixy="0" ixz="0" iyy="1.3927e-04" iyz="0" izz="4.8336e-05"/>
    </inertial>
    <visual><origin xyz="0 0 -0.135"/><geometry><cylinder radius="0.010" length="0.100"/></geometry><material name="tube"/></visual>
    <visual><origin xyz="0 0 -0.185"/><geometry><box size="0.046 0.040 0.065"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.185"/><geometry><box size="0.046 0.040 0.065"/></geometry></collision>
  </link>
  <joint name="fr_joint2" type="revolute">
    <parent link="fr_femur_inner"/><child link="fr_tibia"/>
    <origin xyz="0 0 -0.185"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.57" upper="1.57" effort="10.0" velocity="5.76"/>
    <dynamics damping="0.0952" friction="0.1"/>
  </joint>
  <link name="fr_tibia">
    <inertial>
      <origin xyz="-0.0296 0 -0.06056"/>
      <mass value="0.3"/>
      <inertia ixx="8.4265e-04" ixy="0" ixz="2.3380e-04" iyy="1.0311e-03" iyz="0" izz="2.4177e-04"/>
    </inertial>
    <visual><origin xyz="0 0 -0.115"/><geometry><cylinder radius="0.013" length="0.170"/></geometry><material name="aluminium"/></visual>
    <visual><origin xyz="0 0.030 -0.070"/><geometry><box size="0.035 0.030 0.070"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.115"/><geometry><cylinder radius="0.013" length="0.170"/></geometry></collision>
  </link>
  <joint name="fr_ext1" type="prismatic">
    <parent link="fr_tibia"/><child link="fr_tibia_inner"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.095" effort="100" velocity="0.001"/>
    <dynamics damping="1.0" friction="70"/>
  </joint>
  <link name="fr_tibia_inner">
    <inertial>
      <origin xyz="0 0 -0.14636"/>
      <mass value="0.044"/>
      <inertia ixx="8.1260e-05" ixy="0" ixz="0" iyy="8.5735e-05" iyz="0" izz="7.9331e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.170"/><geometry><cylinder radius="0.010" length="0.120"/></geometry><material name="tube"/></visual>
    <visual><origin xyz="0 0 -0.223"/><geometry><cylinder radius="0.014" length="0.0355"/></geometry><material name="foot"/></visual>
  </link>
  <joint name="fr_foot_joint" type="fixed">
    <parent link="fr_tibia_inner"/><child link="fr_foot"/>
    <origin xyz="0 0 -0.2408"/>
  </joint>
  <link name="fr_foot">
    <inertial>
      <mass value="0.018"/>
      <inertia ixx="1.4518e-06" ixy="0" ixz="0" iyy="1.4518e-06" iyz="0" izz="1.4518e-06"/>
    </inertial>
    <visual><geometry><sphere radius="0.0142"/></geometry><material name="foot"/></visual>
    <collision><geometry><sphere radius="0.0142"/></geometry></collision>
  </link>

  <!-- ===================== leg BR ===================== -->
  <!-- The coxa servo (MX-64AT) is fixed to the body; its horn turns the coxa. -->
  <joint name="br_coxa_servo_joint" type="fixed">
    <parent link="main_body_chassis"/><child link="br_coxa_servo"/>
    <origin xyz="0.1135 -0.2249 -0.0481"/>
  </joint>
  <link name="br_coxa_servo">
    <inertial>
      <origin xyz="0 0 0.01755"/>
      <mass value="0.1295"/>
      <inertia ixx="5.7727e-05" ixy="0" ixz="0" iyy="6.7267e-05" iyz="0" izz="4.4419e-05"/>
    </inertial>
  </link>
  <joint name="br_joint0" type="revolute">
    <parent link="main_body_chassis"/><child link="br_coxa"/>
    <origin xyz="0.1135 -0.2249 -0.0481"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" effort="6.0" velocity="6.597"/>
    <dynamics damping="0.0952" friction="0.1"/>
  </joint>
  <link name="br_coxa">
    <inertial>
      <origin xyz="0 0 -0.03595"/>
      <mass value="0.032"/>
      <inertia ixx="1.5166e-05" ixy="0" ixz="0" iyy="1.9198e-05" iyz="0" izz="9.8400e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.030"/><geometry><box size="0.041 0.061 0.050"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.030"/><geometry><box size="0.041 0.061 0.050"/></geometry></collision>
  </link>
  <joint name="br_joint1" type="revolute">
    <parent link="br_coxa"/><child link="br_femur"/>
    <origin xyz="0 0 -0.072"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.57" upper="1.57" effort="10.0" velocity="5.76"/>
    <dynamics damping="0.0952" friction="0.1"/>
  </joint>
  <link name="br_femur">
    <inertial>
      <origin xyz="-0.0198 0 -0.04702"/>
      <mass value="0.3925"/>
      <inertia ixx="4.5341e-04" ixy="0" ixz="-5.6813e-05" iyy="6.5657e-04" iyz="0" izz="2.8822e-04"/>
    </inertial>
    <visual><origin xyz="0 0 -0.012"/><geometry><box size="0.046 0.040 0.065"/></geometry><material name="servo"/></visual>
    <visual><origin xyz="0 0 -0.105"/><geometry><cylinder radius="0.013" length="0.150"/></geometry><material name="aluminium"/></visual>
    <visual><origin xyz="0 0.030 -0.085"/><geometry><box size="0.035 0.030 0.070"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.105"/><geometry><cylinder radius="0.013" length="0.150"/></geometry></collision>
  </link>
  <joint name="br_ext0" type="prismatic">
    <parent link="br_femur"/><child link="br_femur_inner"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.050" effort="100" velocity="0.001"/>
    <dynamics damping="1.0" friction="80"/>
  </joint>
  <link name="br_femur_inner">
    <inertial>
      <origin xyz="0 0 -0.15812"/>
      <mass value="0.1495"/>
      <inertia ixx="1.2731e-04" ixy="0" ixz="0" iyy="1.3927e-04" iyz="0" izz="4.8336e-05"/>
    </inertial>
    <visual><origin xyz="0 0 -0.135"/><geometry><cylinder radius="0.010" length="0.100"/></geometry><material name="tube"/></visual>
    <visual><origin xyz="0 0 -0.185"/><geometry><box size="0.046 0.040 0.065"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.185"/><geometry><box size="0.046 0.040 0.065"/></geometry></collision>
  </link>
  <joint name="br_joint2" type="revolute">
    <parent link="br_femur_inner"/><child link="br_tibia"/>
    <origin xyz="0 0 -0.185"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.57" upper="1.57" effort="10.0" velocity="5.76"/>
    <dynamics damping="0.0952" friction="0.1"/>
  </joint>
  <link name="br_tibia">
    <inertial>
      <origin xyz="-0.0296 0 -0.06056"/>
      <mass value="0.3"/>
      <inertia ixx="8.4265e-04" ixy="0" ixz="2.3380e-04" iyy="1.0311e-03" iyz="0" izz="2.4177e-04"/>
    </inertial>
    <visual><origin xyz="0 0 -0.115"/><geometry><cylinder radius="0.013" length="0.170"/></geometry><material name="aluminium"/></visual>
    <visual><origin xyz="0 0.030 -0.070"/><geometry><box size="0.035 0.030 0.070"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.115"/><geometry><cylinder radius="0.013" length="0.170"/></geometry></collision>
  </link>
  <joint name="br_ext1" type="prismatic">
    <parent link="br_tibia"/><child link="br_tibia_inner"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.095" effort="100" velocity="0.001"/>
    <dynamics damping="1.0" friction="70"/>
  </joint>
  <link name="br_tibia_inner">
    <inertial>
      <origin xyz="0 0 -0.14636"/>
      <mass value="0.044"/>
      <inertia ixx="8.1260e-05" ixy="0" ixz="0" iyy="8.5735e-05" iyz="0" izz="7.9331e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.170"/><geometry><cylinder radius="0.010" length="0.120"/></geometry><material name="tube"/></visual>
    <visual><origin xyz="0 0 -0.223"/><geometry><cylinder radius="0.014" length="0.0355"/></geometry><material name="foot"/></visual>
  </link>
  <joint name="br_foot_joint" type="fixed">
    <parent link="br_tibia_inner"/><child link="br_foot"/>
    <origin xyz="0 0 -0.2408"/>
  </joint>
  <link name="br_foot">
    <inertial>
      <mass value="0.018"/>
      <inertia ixx="1.4518e-06" ixy="0" ixz="0" iyy="1.4518e-06" iyz="0" izz="1.4518e-06"/>
    </inertial>
    <visual><geometry><sphere radius="0.0142"/></geometry><material name="foot"/></visual>
    <collision><geometry><sphere radius="0.0142"/></geometry></collision>
  </link>

  <!-- ===================== leg BL ===================== -->
  <!-- The coxa servo (MX-64AT) is fixed to the body; its horn turns the coxa. -->
  <joint name="bl_coxa_servo_joint" type="fixed">
    <parent link="main_body_chassis"/><child link="bl_coxa_servo"/>
    <origin xyz="-0.1145 -0.2234 -0.0481"/>
  </joint>
  <link name="bl_coxa_servo">
    <inertial>
      <origin xyz="0 0 0.01755"/>
      <mass value="0.1295"/>
      <inertia ixx="5.7727e-05" ixy="0" ixz="0" iyy="6.7267e-05" iyz="0" izz="4.4419e-05"/>
    </inertial>
  </link>
  <joint name="bl_joint0" type="revolute">
    <parent link="main_body_chassis"/><child link="bl_coxa"/>
    <origin xyz="-0.1145 -0.2234 -0.0481"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" effort="6.0" velocity="6.597"/>
    <dynamics damping="0.0952" friction="0.1"/>
  </joint>
  <link name="bl_coxa">
    <inertial>
      <origin xyz="0 0 -0.03595"/>
      <mass value="0.032"/>
      <inertia ixx="1.5166e-05" ixy="0" ixz="0" iyy="1.9198e-05" iyz="0" izz="9.8400e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.030"/><geometry><box size="0.041 0.061 0.050"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.030"/><geometry><box size="0.041 0.061 0.050"/></geometry></collision>
  </link>
  <joint name="bl_joint1" type="revolute">
    <parent link="bl_coxa"/><child link="bl_femur"/>
    <origin xyz="0 0 -0.072"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.57" upper="1.57" effort="10.0" velocity="5.76"/>
    <dynamics damping="0.0952" friction="0.1"/>
  </joint>
  <link name="bl_femur">
    <inertial>
      <origin xyz="0.0198 0 -0.04702"/>
      <mass value="0.3925"/>
      <inertia ixx="4.5341e-04" ixy="0" ixz="5.6813e-05" iyy="6.5657e-04" iyz="0" izz="2.8822e-04"/>
    </inertial>
    <visual><origin xyz="0 0 -0.012"/><geometry><box size="0.046 0.040 0.065"/></geometry><material name="servo"/></visual>
    <visual><origin xyz="0 0 -0.105"/><geometry><cylinder radius="0.013" length="0.150"/></geometry><material name="aluminium"/></visual>
    <visual><origin xyz="0 0.030 -0.085"/><geometry><box size="0.035 0.030 0.070"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.105"/><geometry><cylinder radius="0.013" length="0.150"/></geometry></collision>
  </link>
  <joint name="bl_ext0" type="prismatic">
    <parent link="bl_femur"/><child link="bl_femur_inner"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.050" effort="100" velocity="0.001"/>
    <dynamics damping="1.0" friction="80"/>
  </joint>
  <link name="bl_femur_inner">
    <inertial>
      <origin xyz="0 0 -0.15812"/>
      <mass value="0.1495"/>
      <inertia ixx="1.2731e-04" ixy="0" ixz="0" iyy="1.3927e-04" iyz="0" izz="4.8336e-05"/>
    </inertial>
    <visual><origin xyz="0 0 -0.135"/><geometry><cylinder radius="0.010" length="0.100"/></geometry><material name="tube"/></visual>
    <visual><origin xyz="0 0 -0.185"/><geometry><box size="0.046 0.040 0.065"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.185"/><geometry><box size="0.046 0.040 0.065"/></geometry></collision>
  </link>
  <joint name="bl_joint2" type="revolute">
    <parent link="bl_femur_inner"/><child link="bl_tibia"/>
    <origin xyz="0 0 -0.185"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.57" upper="1.57" effort="10.0" velocity="5.76"/>
    <dynamics damping="0.0952" friction="0.1"/>
  </joint>
  <link name="bl_tibia">
    <inertial>
      <origin xyz="0.0296 0 -0.06056"/>
      <mass value="0.3"/>
      <inertia ixx="8.4265e-04" ixy="0" ixz="-2.3380e-04" iyy="1.0311e-03" iyz="0" izz="2.4177e-04"/>
    </inertial>
    <visual><origin xyz="0 0 -0.115"/><geometry><cylinder radius="0.013" length="0.170"/></geometry><material name="aluminium"/></visual>
    <visual><origin xyz="0 0.030 -0.070"/><geometry><box size="0.035 0.030 0.070"/></geometry><material name="servo"/></visual>
    <collision><origin xyz="0 0 -0.115"/><geometry><cylinder radius="0.013" length="0.170"/></geometry></collision>
  </link>
  <joint name="bl_ext1" type="prismatic">
    <parent link="bl_tibia"/><child link="bl_tibia_inner"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.095" effort="100" velocity="0.001"/>
    <dynamics damping="1.0" friction="70"/>
  </joint>
  <link name="bl_tibia_inner">
    <inertial>
      <origin xyz="0 0 -0.14636"/>
      <mass value="0.044"/>
      <inertia ixx="8.1260e-05" ixy="0" ixz="0" iyy="8.5735e-05" iyz="0" izz="7.9331e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.170"/><geometry><cylinder radius="0.010" length="0.120"/></geometry><material name="tube"/></visual>
    <visual><origin xyz="0 0 -0.223"/><geometry><cylinder radius="0.014" length="0.0355"/></geometry><material name="foot"/></visual>
  </link>
  <joint name="bl_foot_joint" type="fixed">
    <parent link="bl_tibia_inner"/><child link="bl_foot"/>
    <origin xyz="0 0 -0.2408"/>
  </joint>
  <link name="bl_foot">
    <inertial>
      <mass value="0.018"/>
      <inertia ixx="1.4518e-06" ixy="0" ixz="0" iyy="1.4518e-06" iyz="0" izz="1.4518e-06"/>
    </inertial>
    <visual><geometry><sphere radius="0.0142"/></geometry><material name="foot"/></visual>
    <collision><geometry><sphere radius="0.0142"/></geometry></collision>
  </link>
</robot>

<!-- Musculoskeletal model derived from the OpenSim gait2392 model (opensim-models, Models/Gait2392_Simbody), licensed under the Creative Commons Attribution 3.0 license (CC BY 3.0, http://creativecommons.org/licenses/by/3.0/). Original creation: Delp S.L., Loan J.P., Hoy M.G., Zajac F.E., Topp E.L., Rosen J.M. (1990), An interactive graphics-based model of the lower extremity to study orthopaedic surgical procedures, IEEE Trans. Biomed. Eng. 37:757-767; OpenSim gait2392 model authors Thelen D.G., Seth A., Anderson F.C., Delp S.L. Changes: converted to URDF plus a JSON sidecar by legforce import-osim; muscle strengths replaced by Delp (1990) values (dissertation Table A1); 35 muscles per leg kept. -->
<robot name="delp1990_gait2392_legs">
  <link name="pelvis">
    <inertial>
      <origin xyz="-0.0707 0 0" rpy="0 0 0"/>
      <mass value="11.777"/>
      <inertia ixx="0.1028" ixy="0" ixz="0" iyy="0.0871" iyz="0" izz="0.0579"/>
    </inertial>
  </link>
  <link name="hip_r_frame1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="hip_r_frame2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="femur_r">
    <inertial>
      <origin xyz="0 -0.17 0" rpy="0 0 0"/>
      <mass value="9.3014"/>
      <inertia ixx="0.1339" ixy="0" ixz="0" iyy="0.0351" iyz="0" izz="0.1412"/>
    </inertial>
  </link>
  <link name="tibia_r">
    <inertial>
      <origin xyz="0 -0.1867 0" rpy="0 0 0"/>
      <mass value="3.7075"/>
      <inertia ixx="0.0504" ixy="0" ixz="0" iyy="0.0051" iyz="0" izz="0.0511"/>
    </inertial>
  </link>
  <link name="talus_r">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="calcn_r">
    <inertial>
      <origin xyz="0.1 0.03 0" rpy="0 0 0"/>
      <mass value="1.25"/>
      <inertia ixx="0.0014" ixy="0" ixz="0" iyy="0.0039" iyz="0" izz="0.0041"/>
    </inertial>
  </link>
  <link name="toes_r">
    <inertial>
      <origin xyz="0.0346 0.006 -0.0175" rpy="0 0 0"/>
      <mass value="0.2166"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <link name="hip_l_frame1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="hip_l_frame2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="femur_l">
    <inertial>
      <origin xyz="0 -0.17 0" rpy="0 0 0"/>
      <mass value="9.3014"/>
      <inertia ixx="0.1339" ixy="0" ixz="0" iyy="0.0351" iyz="0" izz="0.1412"/>
    </inertial>
  </link>
  <link name="tibia_l">
    <inertial>
      <origin xyz="0 -0.1867 0" rpy="0 0 0"/>
      <mass value="3.7075"/>
      <inertia ixx="0.0504" ixy="0" ixz="0" iyy="0.0051" iyz="0" izz="0.0511"/>
    </inertial>
  </link>
  <link name="talus_l">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="calcn_l">
    <inertial>
      <origin xyz="0.1 0.03 0" rpy="0 0 0"/>
      <mass value="1.25"/>
      <inertia ixx="0.0014" ixy="0" ixz="0" iyy="0.0039" iyz="0" izz="0.0041"/>
    </inertial>
  </link>
  <link name="toes_l">
    <inertial>
      <origin xyz="0.0346 0.006 0.0175" rpy="0 0 0"/>
      <mass value="0.2166"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="hip_flexion_r" type="revolute">
    <origin xyz="-0.0707 -0.0661 0.0835" rpy="0 -0 0"/>
    <parent link="pelvis"/>
    <child link="hip_r_frame1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="0" velocity="0"/>
  </joint>
  <joint name="hip_adduction_r" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <parent link="hip_r_frame1"/>
    <child link="hip_r_frame2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="0" velocity="0"/>
  </joint>
  <joint name="hip_rotation_r" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <parent link="hip_r_frame2"/>
    <child link="femur_r"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="0" velocity="0"/>
  </joint>
  <joint name="knee_angle_r" type="revolute">
    <origin xyz="-0.004499856517536013 -0.39582069644835033 0" rpy="0 -0 0"/>
    <parent link="femur_r"/>
    <child link="tibia_r"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951" upper="0.17453293" effort="0" velocity="0"/>
  </joint>
  <joint name="ankle_angle_r" type="revolute">
    <origin xyz="0 -0.43 0" rpy="0 -0 0"/>
    <parent link="tibia_r"/>
    <child link="talus_r"/>
    <axis xyz="-0.10501354951145875 -0.17402244919041737 0.9791263154449344"/>
    <limit lower="-1.57079633" upper="1.57079633" effort="0" velocity="0"/>
  </joint>
  <joint name="subtalar_angle_r" type="revolute">
    <origin xyz="-0.04877 -0.04195 0.00792" rpy="0 -0 0"/>
    <parent link="talus_r"/>
    <child link="calcn_r"/>
    <axis xyz="0.7871796068877029 0.6047474576089907 -0.12094948952179817"/>
    <limit lower="-1.57079633" upper="1.57079633" effort="0" velocity="0"/>
  </joint>
  <joint name="mtp_r" type="fixed">
    <origin xyz="0.1788 -0.002 0.00108" rpy="0 -0 0"/>
    <parent link="calcn_r"/>
    <child link="toes_r"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0" effort="0" velocity="0"/>
  </joint>
  <joint name="hip_flexion_l" type="revolute">
    <origin xyz="-0.0707 -0.0661 -0.0835" rpy="0 -0 0"/>
    <parent link="pelvis"/>
    <child link="hip_l_frame1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="0" velocity="0"/>
  </joint>
  <joint name="hip_adduction_l" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <parent link="hip_l_frame1"/>
    <child link="hip_l_frame2"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="0" velocity="0"/>
  </joint>
  <joint name="hip_rotation_l" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <parent link="hip_l_frame2"/>
    <child link="femur_l"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="0" velocity="0"/>
  </joint>
  <joint name="knee_angle_l" type="revolute">
    <origin xyz="-0.004499856517536013 -0.39582069644835033 0" rpy="0 -0 0"/>
    <parent link="femur_l"/>
    <child link="tibia_l"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951" upper="0.17453293" effort="0" velocity="0"/>
  </joint>
  <joint name="ankle_angle_l" type="revolute">
    <origin xyz="0 -0.43 0" rpy="0 -0 0"/>
    <parent link="tibia_l"/>
    <child link="talus_l"/>
    <axis xyz="0.10501354951145875 0.17402244919041737 0.9791263154449344"/>
    <limit lower="-1.57079633" upper="1.57079633" effort="0" velocity="0"/>
  </joint>
  <joint name="subtalar_angle_l" type="revolute">
    <origin xyz="-0.04877 -0.04195 -0.00792" rpy="0 -0 0"/>
    <parent link="talus_l"/>
    <child link="calcn_l"/>
    <axis xyz="-0.7871796068877029 -0.6047474576089907 -0.12094948952179817"/>
    <limit lower="-1.57079633" upper="1.57079633" effort="0" velocity="0"/>
  </joint>
  <joint name="mtp_l" type="fixed">
    <origin xyz="0.1788 -0.002 -0.00108" rpy="0 -0 0"/>
    <parent link="calcn_l"/>
    <child link="toes_l"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0" effort="0" velocity="0"/>
  </joint>
</robot>

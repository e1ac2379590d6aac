<?xml version="1.0"?>
<!--
  Branched benchmark tree: 384 revolute joints in a binary tree, written by
  scripts/generate_tree_models.py (do not edit by hand). Fixed base `link000`.

  Joint `jK` (K = 001..384, zero-padded) carries link `linkK`; its parent is link K / 2
  (integer division; link 000 is the base), so joint K sits at depth floor(log2 K) and the longest
  path from the base holds 9 joints. Joint axes cycle z, y, x with the depth. The two children of a
  link sit 0.1 m along its x, 0.04 m to either side along y. Link K: a solid rod 0.1 m long along
  x, mass 1 / (1 + depth / 4) kg, centre of mass at (0.05, 0, 0). Frame `tip` on the last link.
-->
<robot name="binary_tree384">
  <link name="link000">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00333333" ixy="0" ixz="0" iyy="0.00333333" iyz="0" izz="0.00333333"/>
    </inertial>
  </link>
  <joint name="j001" type="revolute">
    <parent link="link000"/>
    <child link="link001"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link001">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.000933333" iyz="0" izz="0.000933333"/>
    </inertial>
  </link>
  <joint name="j002" type="revolute">
    <parent link="link001"/>
    <child link="link002"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link002">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00016" ixy="0" ixz="0" iyy="0.000746667" iyz="0" izz="0.000746667"/>
    </inertial>
  </link>
  <joint name="j003" type="revolute">
    <parent link="link001"/>
    <child link="link003"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link003">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00016" ixy="0" ixz="0" iyy="0.000746667" iyz="0" izz="0.000746667"/>
    </inertial>
  </link>
  <joint name="j004" type="revolute">
    <parent link="link002"/>
    <child link="link004"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link004">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.666667"/>
      <inertia ixx="0.000133333" ixy="0" ixz="0" iyy="0.000622222" iyz="0" izz="0.000622222"/>
    </inertial>
  </link>
  <joint name="j005" type="revolute">
    <parent link="link002"/>
    <child link="link005"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link005">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.666667"/>
      <inertia ixx="0.000133333" ixy="0" ixz="0" iyy="0.000622222" iyz="0" izz="0.000622222"/>
    </inertial>
  </link>
  <joint name="j006" type="revolute">
    <parent link="link003"/>
    <child link="link006"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link006">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.666667"/>
      <inertia ixx="0.000133333" ixy="0" ixz="0" iyy="0.000622222" iyz="0" izz="0.000622222"/>
    </inertial>
  </link>
  <joint name="j007" type="revolute">
    <parent link="link003"/>
    <child link="link007"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link007">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.666667"/>
      <inertia ixx="0.000133333" ixy="0" ixz="0" iyy="0.000622222" iyz="0" izz="0.000622222"/>
    </inertial>
  </link>
  <joint name="j008" type="revolute">
    <parent link="link004"/>
    <child link="link008"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link008">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.571429"/>
      <inertia ixx="0.000114286" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
  </link>
  <joint name="j009" type="revolute">
    <parent link="link004"/>
    <child link="link009"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link009">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.571429"/>
      <inertia ixx="0.000114286" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
  </link>
  <joint name="j010" type="revolute">
    <parent link="link005"/>
    <child link="link010"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link010">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.571429"/>
      <inertia ixx="0.000114286" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
  </link>
  <joint name="j011" type="revolute">
    <parent link="link005"/>
    <child link="link011"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link011">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.571429"/>
      <inertia ixx="0.000114286" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
  </link>
  <joint name="j012" type="revolute">
    <parent link="link006"/>
    <child link="link012"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link012">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.571429"/>
      <inertia ixx="0.000114286" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
  </link>
  <joint name="j013" type="revolute">
    <parent link="link006"/>
    <child link="link013"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link013">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.571429"/>
      <inertia ixx="0.000114286" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
  </link>
  <joint name="j014" type="revolute">
    <parent link="link007"/>
    <child link="link014"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link014">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.571429"/>
      <inertia ixx="0.000114286" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
  </link>
  <joint name="j015" type="revolute">
    <parent link="link007"/>
    <child link="link015"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link015">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.571429"/>
      <inertia ixx="0.000114286" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
  </link>
  <joint name="j016" type="revolute">
    <parent link="link008"/>
    <child link="link016"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link016">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j017" type="revolute">
    <parent link="link008"/>
    <child link="link017"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link017">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j018" type="revolute">
    <parent link="link009"/>
    <child link="link018"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link018">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j019" type="revolute">
    <parent link="link009"/>
    <child link="link019"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link019">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j020" type="revolute">
    <parent link="link010"/>
    <child link="link020"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link020">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j021" type="revolute">
    <parent link="link010"/>
    <child link="link021"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link021">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j022" type="revolute">
    <parent link="link011"/>
    <child link="link022"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link022">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j023" type="revolute">
    <parent link="link011"/>
    <child link="link023"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link023">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j024" type="revolute">
    <parent link="link012"/>
    <child link="link024"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link024">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j025" type="revolute">
    <parent link="link012"/>
    <child link="link025"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link025">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j026" type="revolute">
    <parent link="link013"/>
    <child link="link026"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link026">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j027" type="revolute">
    <parent link="link013"/>
    <child link="link027"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link027">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j028" type="revolute">
    <parent link="link014"/>
    <child link="link028"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link028">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j029" type="revolute">
    <parent link="link014"/>
    <child link="link029"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link029">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j030" type="revolute">
    <parent link="link015"/>
    <child link="link030"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link030">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j031" type="revolute">
    <parent link="link015"/>
    <child link="link031"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link031">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.000466667"/>
    </inertial>
  </link>
  <joint name="j032" type="revolute">
    <parent link="link016"/>
    <child link="link032"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link032">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j033" type="revolute">
    <parent link="link016"/>
    <child link="link033"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link033">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j034" type="revolute">
    <parent link="link017"/>
    <child link="link034"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link034">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j035" type="revolute">
    <parent link="link017"/>
    <child link="link035"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link035">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j036" type="revolute">
    <parent link="link018"/>
    <child link="link036"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link036">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j037" type="revolute">
    <parent link="link018"/>
    <child link="link037"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link037">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j038" type="revolute">
    <parent link="link019"/>
    <child link="link038"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link038">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j039" type="revolute">
    <parent link="link019"/>
    <child link="link039"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link039">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j040" type="revolute">
    <parent link="link020"/>
    <child link="link040"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link040">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j041" type="revolute">
    <parent link="link020"/>
    <child link="link041"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link041">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j042" type="revolute">
    <parent link="link021"/>
    <child link="link042"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link042">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j043" type="revolute">
    <parent link="link021"/>
    <child link="link043"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link043">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j044" type="revolute">
    <parent link="link022"/>
    <child link="link044"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link044">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j045" type="revolute">
    <parent link="link022"/>
    <child link="link045"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link045">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j046" type="revolute">
    <parent link="link023"/>
    <child link="link046"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link046">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j047" type="revolute">
    <parent link="link023"/>
    <child link="link047"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link047">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j048" type="revolute">
    <parent link="link024"/>
    <child link="link048"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link048">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j049" type="revolute">
    <parent link="link024"/>
    <child link="link049"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link049">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j050" type="revolute">
    <parent link="link025"/>
    <child link="link050"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link050">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j051" type="revolute">
    <parent link="link025"/>
    <child link="link051"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link051">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j052" type="revolute">
    <parent link="link026"/>
    <child link="link052"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link052">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j053" type="revolute">
    <parent link="link026"/>
    <child link="link053"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link053">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j054" type="revolute">
    <parent link="link027"/>
    <child link="link054"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link054">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j055" type="revolute">
    <parent link="link027"/>
    <child link="link055"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link055">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j056" type="revolute">
    <parent link="link028"/>
    <child link="link056"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link056">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j057" type="revolute">
    <parent link="link028"/>
    <child link="link057"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link057">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j058" type="revolute">
    <parent link="link029"/>
    <child link="link058"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link058">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j059" type="revolute">
    <parent link="link029"/>
    <child link="link059"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link059">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j060" type="revolute">
    <parent link="link030"/>
    <child link="link060"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link060">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j061" type="revolute">
    <parent link="link030"/>
    <child link="link061"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link061">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j062" type="revolute">
    <parent link="link031"/>
    <child link="link062"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link062">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j063" type="revolute">
    <parent link="link031"/>
    <child link="link063"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link063">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.444444"/>
      <inertia ixx="8.88889e-05" ixy="0" ixz="0" iyy="0.000414815" iyz="0" izz="0.000414815"/>
    </inertial>
  </link>
  <joint name="j064" type="revolute">
    <parent link="link032"/>
    <child link="link064"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link064">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j065" type="revolute">
    <parent link="link032"/>
    <child link="link065"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link065">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j066" type="revolute">
    <parent link="link033"/>
    <child link="link066"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link066">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j067" type="revolute">
    <parent link="link033"/>
    <child link="link067"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link067">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j068" type="revolute">
    <parent link="link034"/>
    <child link="link068"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link068">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j069" type="revolute">
    <parent link="link034"/>
    <child link="link069"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link069">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j070" type="revolute">
    <parent link="link035"/>
    <child link="link070"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link070">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j071" type="revolute">
    <parent link="link035"/>
    <child link="link071"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link071">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j072" type="revolute">
    <parent link="link036"/>
    <child link="link072"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link072">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j073" type="revolute">
    <parent link="link036"/>
    <child link="link073"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link073">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j074" type="revolute">
    <parent link="link037"/>
    <child link="link074"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link074">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j075" type="revolute">
    <parent link="link037"/>
    <child link="link075"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link075">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j076" type="revolute">
    <parent link="link038"/>
    <child link="link076"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link076">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j077" type="revolute">
    <parent link="link038"/>
    <child link="link077"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link077">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j078" type="revolute">
    <parent link="link039"/>
    <child link="link078"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link078">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j079" type="revolute">
    <parent link="link039"/>
    <child link="link079"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link079">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j080" type="revolute">
    <parent link="link040"/>
    <child link="link080"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link080">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j081" type="revolute">
    <parent link="link040"/>
    <child link="link081"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link081">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j082" type="revolute">
    <parent link="link041"/>
    <child link="link082"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link082">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j083" type="revolute">
    <parent link="link041"/>
    <child link="link083"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link083">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j084" type="revolute">
    <parent link="link042"/>
    <child link="link084"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link084">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j085" type="revolute">
    <parent link="link042"/>
    <child link="link085"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link085">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j086" type="revolute">
    <parent link="link043"/>
    <child link="link086"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link086">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j087" type="revolute">
    <parent link="link043"/>
    <child link="link087"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link087">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j088" type="revolute">
    <parent link="link044"/>
    <child link="link088"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link088">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j089" type="revolute">
    <parent link="link044"/>
    <child link="link089"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link089">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j090" type="revolute">
    <parent link="link045"/>
    <child link="link090"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link090">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j091" type="revolute">
    <parent link="link045"/>
    <child link="link091"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link091">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j092" type="revolute">
    <parent link="link046"/>
    <child link="link092"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link092">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j093" type="revolute">
    <parent link="link046"/>
    <child link="link093"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link093">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j094" type="revolute">
    <parent link="link047"/>
    <child link="link094"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link094">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j095" type="revolute">
    <parent link="link047"/>
    <child link="link095"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link095">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j096" type="revolute">
    <parent link="link048"/>
    <child link="link096"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link096">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j097" type="revolute">
    <parent link="link048"/>
    <child link="link097"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link097">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j098" type="revolute">
    <parent link="link049"/>
    <child link="link098"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link098">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j099" type="revolute">
    <parent link="link049"/>
    <child link="link099"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link099">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j100" type="revolute">
    <parent link="link050"/>
    <child link="link100"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link100">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j101" type="revolute">
    <parent link="link050"/>
    <child link="link101"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link101">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j102" type="revolute">
    <parent link="link051"/>
    <child link="link102"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link102">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j103" type="revolute">
    <parent link="link051"/>
    <child link="link103"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link103">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j104" type="revolute">
    <parent link="link052"/>
    <child link="link104"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link104">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j105" type="revolute">
    <parent link="link052"/>
    <child link="link105"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link105">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j106" type="revolute">
    <parent link="link053"/>
    <child link="link106"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link106">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j107" type="revolute">
    <parent link="link053"/>
    <child link="link107"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link107">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j108" type="revolute">
    <parent link="link054"/>
    <child link="link108"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link108">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j109" type="revolute">
    <parent link="link054"/>
    <child link="link109"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link109">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j110" type="revolute">
    <parent link="link055"/>
    <child link="link110"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link110">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j111" type="revolute">
    <parent link="link055"/>
    <child link="link111"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link111">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j112" type="revolute">
    <parent link="link056"/>
    <child link="link112"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link112">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j113" type="revolute">
    <parent link="link056"/>
    <child link="link113"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link113">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j114" type="revolute">
    <parent link="link057"/>
    <child link="link114"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link114">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j115" type="revolute">
    <parent link="link057"/>
    <child link="link115"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link115">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j116" type="revolute">
    <parent link="link058"/>
    <child link="link116"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link116">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j117" type="revolute">
    <parent link="link058"/>
    <child link="link117"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link117">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j118" type="revolute">
    <parent link="link059"/>
    <child link="link118"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link118">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j119" type="revolute">
    <parent link="link059"/>
    <child link="link119"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link119">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j120" type="revolute">
    <parent link="link060"/>
    <child link="link120"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link120">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j121" type="revolute">
    <parent link="link060"/>
    <child link="link121"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link121">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j122" type="revolute">
    <parent link="link061"/>
    <child link="link122"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link122">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j123" type="revolute">
    <parent link="link061"/>
    <child link="link123"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link123">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j124" type="revolute">
    <parent link="link062"/>
    <child link="link124"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link124">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j125" type="revolute">
    <parent link="link062"/>
    <child link="link125"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link125">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j126" type="revolute">
    <parent link="link063"/>
    <child link="link126"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link126">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j127" type="revolute">
    <parent link="link063"/>
    <child link="link127"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link127">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="0.000373333" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="j128" type="revolute">
    <parent link="link064"/>
    <child link="link128"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link128">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j129" type="revolute">
    <parent link="link064"/>
    <child link="link129"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link129">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j130" type="revolute">
    <parent link="link065"/>
    <child link="link130"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link130">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j131" type="revolute">
    <parent link="link065"/>
    <child link="link131"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link131">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j132" type="revolute">
    <parent link="link066"/>
    <child link="link132"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link132">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j133" type="revolute">
    <parent link="link066"/>
    <child link="link133"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link133">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j134" type="revolute">
    <parent link="link067"/>
    <child link="link134"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link134">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j135" type="revolute">
    <parent link="link067"/>
    <child link="link135"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link135">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j136" type="revolute">
    <parent link="link068"/>
    <child link="link136"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link136">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j137" type="revolute">
    <parent link="link068"/>
    <child link="link137"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link137">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j138" type="revolute">
    <parent link="link069"/>
    <child link="link138"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link138">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j139" type="revolute">
    <parent link="link069"/>
    <child link="link139"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link139">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j140" type="revolute">
    <parent link="link070"/>
    <child link="link140"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link140">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j141" type="revolute">
    <parent link="link070"/>
    <child link="link141"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link141">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j142" type="revolute">
    <parent link="link071"/>
    <child link="link142"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link142">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j143" type="revolute">
    <parent link="link071"/>
    <child link="link143"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link143">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j144" type="revolute">
    <parent link="link072"/>
    <child link="link144"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link144">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j145" type="revolute">
    <parent link="link072"/>
    <child link="link145"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link145">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j146" type="revolute">
    <parent link="link073"/>
    <child link="link146"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link146">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j147" type="revolute">
    <parent link="link073"/>
    <child link="link147"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link147">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j148" type="revolute">
    <parent link="link074"/>
    <child link="link148"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link148">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j149" type="revolute">
    <parent link="link074"/>
    <child link="link149"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link149">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j150" type="revolute">
    <parent link="link075"/>
    <child link="link150"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link150">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j151" type="revolute">
    <parent link="link075"/>
    <child link="link151"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link151">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j152" type="revolute">
    <parent link="link076"/>
    <child link="link152"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link152">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j153" type="revolute">
    <parent link="link076"/>
    <child link="link153"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link153">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j154" type="revolute">
    <parent link="link077"/>
    <child link="link154"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link154">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j155" type="revolute">
    <parent link="link077"/>
    <child link="link155"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link155">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j156" type="revolute">
    <parent link="link078"/>
    <child link="link156"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link156">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j157" type="revolute">
    <parent link="link078"/>
    <child link="link157"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link157">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j158" type="revolute">
    <parent link="link079"/>
    <child link="link158"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link158">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j159" type="revolute">
    <parent link="link079"/>
    <child link="link159"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link159">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j160" type="revolute">
    <parent link="link080"/>
    <child link="link160"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link160">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j161" type="revolute">
    <parent link="link080"/>
    <child link="link161"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link161">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j162" type="revolute">
    <parent link="link081"/>
    <child link="link162"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link162">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j163" type="revolute">
    <parent link="link081"/>
    <child link="link163"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link163">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j164" type="revolute">
    <parent link="link082"/>
    <child link="link164"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link164">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j165" type="revolute">
    <parent link="link082"/>
    <child link="link165"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link165">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j166" type="revolute">
    <parent link="link083"/>
    <child link="link166"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link166">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j167" type="revolute">
    <parent link="link083"/>
    <child link="link167"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link167">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j168" type="revolute">
    <parent link="link084"/>
    <child link="link168"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link168">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j169" type="revolute">
    <parent link="link084"/>
    <child link="link169"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link169">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j170" type="revolute">
    <parent link="link085"/>
    <child link="link170"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link170">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j171" type="revolute">
    <parent link="link085"/>
    <child link="link171"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link171">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j172" type="revolute">
    <parent link="link086"/>
    <child link="link172"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link172">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j173" type="revolute">
    <parent link="link086"/>
    <child link="link173"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link173">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j174" type="revolute">
    <parent link="link087"/>
    <child link="link174"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link174">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j175" type="revolute">
    <parent link="link087"/>
    <child link="link175"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link175">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j176" type="revolute">
    <parent link="link088"/>
    <child link="link176"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link176">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j177" type="revolute">
    <parent link="link088"/>
    <child link="link177"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link177">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j178" type="revolute">
    <parent link="link089"/>
    <child link="link178"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link178">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j179" type="revolute">
    <parent link="link089"/>
    <child link="link179"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link179">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j180" type="revolute">
    <parent link="link090"/>
    <child link="link180"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link180">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j181" type="revolute">
    <parent link="link090"/>
    <child link="link181"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link181">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j182" type="revolute">
    <parent link="link091"/>
    <child link="link182"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link182">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j183" type="revolute">
    <parent link="link091"/>
    <child link="link183"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link183">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j184" type="revolute">
    <parent link="link092"/>
    <child link="link184"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link184">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j185" type="revolute">
    <parent link="link092"/>
    <child link="link185"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link185">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j186" type="revolute">
    <parent link="link093"/>
    <child link="link186"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link186">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j187" type="revolute">
    <parent link="link093"/>
    <child link="link187"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link187">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j188" type="revolute">
    <parent link="link094"/>
    <child link="link188"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link188">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j189" type="revolute">
    <parent link="link094"/>
    <child link="link189"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link189">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j190" type="revolute">
    <parent link="link095"/>
    <child link="link190"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link190">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j191" type="revolute">
    <parent link="link095"/>
    <child link="link191"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link191">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j192" type="revolute">
    <parent link="link096"/>
    <child link="link192"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link192">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j193" type="revolute">
    <parent link="link096"/>
    <child link="link193"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link193">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j194" type="revolute">
    <parent link="link097"/>
    <child link="link194"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link194">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j195" type="revolute">
    <parent link="link097"/>
    <child link="link195"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link195">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j196" type="revolute">
    <parent link="link098"/>
    <child link="link196"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link196">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j197" type="revolute">
    <parent link="link098"/>
    <child link="link197"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link197">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j198" type="revolute">
    <parent link="link099"/>
    <child link="link198"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link198">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j199" type="revolute">
    <parent link="link099"/>
    <child link="link199"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link199">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j200" type="revolute">
    <parent link="link100"/>
    <child link="link200"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link200">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j201" type="revolute">
    <parent link="link100"/>
    <child link="link201"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link201">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j202" type="revolute">
    <parent link="link101"/>
    <child link="link202"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link202">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j203" type="revolute">
    <parent link="link101"/>
    <child link="link203"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link203">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j204" type="revolute">
    <parent link="link102"/>
    <child link="link204"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link204">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j205" type="revolute">
    <parent link="link102"/>
    <child link="link205"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link205">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j206" type="revolute">
    <parent link="link103"/>
    <child link="link206"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link206">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j207" type="revolute">
    <parent link="link103"/>
    <child link="link207"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link207">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j208" type="revolute">
    <parent link="link104"/>
    <child link="link208"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link208">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j209" type="revolute">
    <parent link="link104"/>
    <child link="link209"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link209">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j210" type="revolute">
    <parent link="link105"/>
    <child link="link210"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link210">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j211" type="revolute">
    <parent link="link105"/>
    <child link="link211"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link211">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j212" type="revolute">
    <parent link="link106"/>
    <child link="link212"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link212">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j213" type="revolute">
    <parent link="link106"/>
    <child link="link213"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link213">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j214" type="revolute">
    <parent link="link107"/>
    <child link="link214"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link214">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j215" type="revolute">
    <parent link="link107"/>
    <child link="link215"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link215">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j216" type="revolute">
    <parent link="link108"/>
    <child link="link216"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link216">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j217" type="revolute">
    <parent link="link108"/>
    <child link="link217"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link217">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j218" type="revolute">
    <parent link="link109"/>
    <child link="link218"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link218">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j219" type="revolute">
    <parent link="link109"/>
    <child link="link219"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link219">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j220" type="revolute">
    <parent link="link110"/>
    <child link="link220"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link220">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j221" type="revolute">
    <parent link="link110"/>
    <child link="link221"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link221">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j222" type="revolute">
    <parent link="link111"/>
    <child link="link222"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link222">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j223" type="revolute">
    <parent link="link111"/>
    <child link="link223"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link223">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j224" type="revolute">
    <parent link="link112"/>
    <child link="link224"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link224">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j225" type="revolute">
    <parent link="link112"/>
    <child link="link225"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link225">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j226" type="revolute">
    <parent link="link113"/>
    <child link="link226"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link226">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j227" type="revolute">
    <parent link="link113"/>
    <child link="link227"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link227">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j228" type="revolute">
    <parent link="link114"/>
    <child link="link228"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link228">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j229" type="revolute">
    <parent link="link114"/>
    <child link="link229"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link229">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j230" type="revolute">
    <parent link="link115"/>
    <child link="link230"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link230">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j231" type="revolute">
    <parent link="link115"/>
    <child link="link231"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link231">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j232" type="revolute">
    <parent link="link116"/>
    <child link="link232"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link232">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j233" type="revolute">
    <parent link="link116"/>
    <child link="link233"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link233">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j234" type="revolute">
    <parent link="link117"/>
    <child link="link234"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link234">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j235" type="revolute">
    <parent link="link117"/>
    <child link="link235"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link235">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j236" type="revolute">
    <parent link="link118"/>
    <child link="link236"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link236">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j237" type="revolute">
    <parent link="link118"/>
    <child link="link237"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link237">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j238" type="revolute">
    <parent link="link119"/>
    <child link="link238"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link238">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j239" type="revolute">
    <parent link="link119"/>
    <child link="link239"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link239">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j240" type="revolute">
    <parent link="link120"/>
    <child link="link240"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link240">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j241" type="revolute">
    <parent link="link120"/>
    <child link="link241"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link241">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j242" type="revolute">
    <parent link="link121"/>
    <child link="link242"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link242">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j243" type="revolute">
    <parent link="link121"/>
    <child link="link243"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link243">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j244" type="revolute">
    <parent link="link122"/>
    <child link="link244"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link244">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j245" type="revolute">
    <parent link="link122"/>
    <child link="link245"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link245">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j246" type="revolute">
    <parent link="link123"/>
    <child link="link246"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link246">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j247" type="revolute">
    <parent link="link123"/>
    <child link="link247"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link247">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j248" type="revolute">
    <parent link="link124"/>
    <child link="link248"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link248">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j249" type="revolute">
    <parent link="link124"/>
    <child link="link249"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link249">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j250" type="revolute">
    <parent link="link125"/>
    <child link="link250"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link250">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j251" type="revolute">
    <parent link="link125"/>
    <child link="link251"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link251">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j252" type="revolute">
    <parent link="link126"/>
    <child link="link252"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link252">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j253" type="revolute">
    <parent link="link126"/>
    <child link="link253"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link253">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j254" type="revolute">
    <parent link="link127"/>
    <child link="link254"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link254">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j255" type="revolute">
    <parent link="link127"/>
    <child link="link255"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link255">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.363636"/>
      <inertia ixx="7.27273e-05" ixy="0" ixz="0" iyy="0.000339394" iyz="0" izz="0.000339394"/>
    </inertial>
  </link>
  <joint name="j256" type="revolute">
    <parent link="link128"/>
    <child link="link256"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link256">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j257" type="revolute">
    <parent link="link128"/>
    <child link="link257"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link257">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j258" type="revolute">
    <parent link="link129"/>
    <child link="link258"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link258">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j259" type="revolute">
    <parent link="link129"/>
    <child link="link259"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link259">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j260" type="revolute">
    <parent link="link130"/>
    <child link="link260"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link260">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j261" type="revolute">
    <parent link="link130"/>
    <child link="link261"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link261">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j262" type="revolute">
    <parent link="link131"/>
    <child link="link262"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link262">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j263" type="revolute">
    <parent link="link131"/>
    <child link="link263"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link263">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j264" type="revolute">
    <parent link="link132"/>
    <child link="link264"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link264">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j265" type="revolute">
    <parent link="link132"/>
    <child link="link265"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link265">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j266" type="revolute">
    <parent link="link133"/>
    <child link="link266"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link266">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j267" type="revolute">
    <parent link="link133"/>
    <child link="link267"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link267">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j268" type="revolute">
    <parent link="link134"/>
    <child link="link268"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link268">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j269" type="revolute">
    <parent link="link134"/>
    <child link="link269"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link269">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j270" type="revolute">
    <parent link="link135"/>
    <child link="link270"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link270">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j271" type="revolute">
    <parent link="link135"/>
    <child link="link271"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link271">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j272" type="revolute">
    <parent link="link136"/>
    <child link="link272"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link272">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j273" type="revolute">
    <parent link="link136"/>
    <child link="link273"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link273">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j274" type="revolute">
    <parent link="link137"/>
    <child link="link274"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link274">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j275" type="revolute">
    <parent link="link137"/>
    <child link="link275"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link275">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j276" type="revolute">
    <parent link="link138"/>
    <child link="link276"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link276">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j277" type="revolute">
    <parent link="link138"/>
    <child link="link277"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link277">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j278" type="revolute">
    <parent link="link139"/>
    <child link="link278"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link278">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j279" type="revolute">
    <parent link="link139"/>
    <child link="link279"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link279">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j280" type="revolute">
    <parent link="link140"/>
    <child link="link280"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link280">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j281" type="revolute">
    <parent link="link140"/>
    <child link="link281"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link281">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j282" type="revolute">
    <parent link="link141"/>
    <child link="link282"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link282">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j283" type="revolute">
    <parent link="link141"/>
    <child link="link283"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link283">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j284" type="revolute">
    <parent link="link142"/>
    <child link="link284"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link284">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j285" type="revolute">
    <parent link="link142"/>
    <child link="link285"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link285">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j286" type="revolute">
    <parent link="link143"/>
    <child link="link286"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link286">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j287" type="revolute">
    <parent link="link143"/>
    <child link="link287"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link287">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j288" type="revolute">
    <parent link="link144"/>
    <child link="link288"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link288">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j289" type="revolute">
    <parent link="link144"/>
    <child link="link289"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link289">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j290" type="revolute">
    <parent link="link145"/>
    <child link="link290"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link290">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j291" type="revolute">
    <parent link="link145"/>
    <child link="link291"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link291">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j292" type="revolute">
    <parent link="link146"/>
    <child link="link292"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link292">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j293" type="revolute">
    <parent link="link146"/>
    <child link="link293"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link293">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j294" type="revolute">
    <parent link="link147"/>
    <child link="link294"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link294">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j295" type="revolute">
    <parent link="link147"/>
    <child link="link295"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link295">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j296" type="revolute">
    <parent link="link148"/>
    <child link="link296"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link296">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j297" type="revolute">
    <parent link="link148"/>
    <child link="link297"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link297">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j298" type="revolute">
    <parent link="link149"/>
    <child link="link298"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link298">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j299" type="revolute">
    <parent link="link149"/>
    <child link="link299"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link299">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j300" type="revolute">
    <parent link="link150"/>
    <child link="link300"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link300">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j301" type="revolute">
    <parent link="link150"/>
    <child link="link301"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link301">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j302" type="revolute">
    <parent link="link151"/>
    <child link="link302"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link302">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j303" type="revolute">
    <parent link="link151"/>
    <child link="link303"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link303">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j304" type="revolute">
    <parent link="link152"/>
    <child link="link304"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link304">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j305" type="revolute">
    <parent link="link152"/>
    <child link="link305"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link305">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j306" type="revolute">
    <parent link="link153"/>
    <child link="link306"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link306">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j307" type="revolute">
    <parent link="link153"/>
    <child link="link307"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link307">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j308" type="revolute">
    <parent link="link154"/>
    <child link="link308"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link308">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j309" type="revolute">
    <parent link="link154"/>
    <child link="link309"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link309">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j310" type="revolute">
    <parent link="link155"/>
    <child link="link310"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link310">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j311" type="revolute">
    <parent link="link155"/>
    <child link="link311"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link311">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j312" type="revolute">
    <parent link="link156"/>
    <child link="link312"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link312">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j313" type="revolute">
    <parent link="link156"/>
    <child link="link313"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link313">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j314" type="revolute">
    <parent link="link157"/>
    <child link="link314"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link314">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j315" type="revolute">
    <parent link="link157"/>
    <child link="link315"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link315">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j316" type="revolute">
    <parent link="link158"/>
    <child link="link316"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link316">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j317" type="revolute">
    <parent link="link158"/>
    <child link="link317"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link317">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j318" type="revolute">
    <parent link="link159"/>
    <child link="link318"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link318">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j319" type="revolute">
    <parent link="link159"/>
    <child link="link319"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link319">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j320" type="revolute">
    <parent link="link160"/>
    <child link="link320"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link320">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j321" type="revolute">
    <parent link="link160"/>
    <child link="link321"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link321">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j322" type="revolute">
    <parent link="link161"/>
    <child link="link322"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link322">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j323" type="revolute">
    <parent link="link161"/>
    <child link="link323"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link323">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j324" type="revolute">
    <parent link="link162"/>
    <child link="link324"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link324">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j325" type="revolute">
    <parent link="link162"/>
    <child link="link325"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link325">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j326" type="revolute">
    <parent link="link163"/>
    <child link="link326"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link326">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j327" type="revolute">
    <parent link="link163"/>
    <child link="link327"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link327">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j328" type="revolute">
    <parent link="link164"/>
    <child link="link328"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link328">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j329" type="revolute">
    <parent link="link164"/>
    <child link="link329"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link329">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j330" type="revolute">
    <parent link="link165"/>
    <child link="link330"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link330">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j331" type="revolute">
    <parent link="link165"/>
    <child link="link331"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link331">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j332" type="revolute">
    <parent link="link166"/>
    <child link="link332"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link332">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j333" type="revolute">
    <parent link="link166"/>
    <child link="link333"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link333">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j334" type="revolute">
    <parent link="link167"/>
    <child link="link334"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link334">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j335" type="revolute">
    <parent link="link167"/>
    <child link="link335"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link335">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j336" type="revolute">
    <parent link="link168"/>
    <child link="link336"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link336">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j337" type="revolute">
    <parent link="link168"/>
    <child link="link337"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link337">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j338" type="revolute">
    <parent link="link169"/>
    <child link="link338"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link338">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j339" type="revolute">
    <parent link="link169"/>
    <child link="link339"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link339">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j340" type="revolute">
    <parent link="link170"/>
    <child link="link340"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link340">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j341" type="revolute">
    <parent link="link170"/>
    <child link="link341"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link341">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j342" type="revolute">
    <parent link="link171"/>
    <child link="link342"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link342">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j343" type="revolute">
    <parent link="link171"/>
    <child link="link343"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link343">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j344" type="revolute">
    <parent link="link172"/>
    <child link="link344"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link344">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j345" type="revolute">
    <parent link="link172"/>
    <child link="link345"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link345">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j346" type="revolute">
    <parent link="link173"/>
    <child link="link346"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link346">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j347" type="revolute">
    <parent link="link173"/>
    <child link="link347"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link347">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j348" type="revolute">
    <parent link="link174"/>
    <child link="link348"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link348">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j349" type="revolute">
    <parent link="link174"/>
    <child link="link349"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link349">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j350" type="revolute">
    <parent link="link175"/>
    <child link="link350"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link350">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j351" type="revolute">
    <parent link="link175"/>
    <child link="link351"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link351">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j352" type="revolute">
    <parent link="link176"/>
    <child link="link352"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link352">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j353" type="revolute">
    <parent link="link176"/>
    <child link="link353"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link353">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j354" type="revolute">
    <parent link="link177"/>
    <child link="link354"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link354">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j355" type="revolute">
    <parent link="link177"/>
    <child link="link355"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link355">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j356" type="revolute">
    <parent link="link178"/>
    <child link="link356"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link356">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j357" type="revolute">
    <parent link="link178"/>
    <child link="link357"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link357">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j358" type="revolute">
    <parent link="link179"/>
    <child link="link358"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link358">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j359" type="revolute">
    <parent link="link179"/>
    <child link="link359"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link359">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j360" type="revolute">
    <parent link="link180"/>
    <child link="link360"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link360">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j361" type="revolute">
    <parent link="link180"/>
    <child link="link361"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link361">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j362" type="revolute">
    <parent link="link181"/>
    <child link="link362"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link362">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j363" type="revolute">
    <parent link="link181"/>
    <child link="link363"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link363">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j364" type="revolute">
    <parent link="link182"/>
    <child link="link364"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link364">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j365" type="revolute">
    <parent link="link182"/>
    <child link="link365"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link365">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j366" type="revolute">
    <parent link="link183"/>
    <child link="link366"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link366">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j367" type="revolute">
    <parent link="link183"/>
    <child link="link367"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link367">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j368" type="revolute">
    <parent link="link184"/>
    <child link="link368"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link368">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j369" type="revolute">
    <parent link="link184"/>
    <child link="link369"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link369">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j370" type="revolute">
    <parent link="link185"/>
    <child link="link370"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link370">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j371" type="revolute">
    <parent link="link185"/>
    <child link="link371"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link371">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j372" type="revolute">
    <parent link="link186"/>
    <child link="link372"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link372">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j373" type="revolute">
    <parent link="link186"/>
    <child link="link373"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link373">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j374" type="revolute">
    <parent link="link187"/>
    <child link="link374"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link374">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j375" type="revolute">
    <parent link="link187"/>
    <child link="link375"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link375">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j376" type="revolute">
    <parent link="link188"/>
    <child link="link376"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link376">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j377" type="revolute">
    <parent link="link188"/>
    <child link="link377"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link377">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j378" type="revolute">
    <parent link="link189"/>
    <child link="link378"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link378">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j379" type="revolute">
    <parent link="link189"/>
    <child link="link379"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link379">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j380" type="revolute">
    <parent link="link190"/>
    <child link="link380"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link380">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j381" type="revolute">
    <parent link="link190"/>
    <child link="link381"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link381">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j382" type="revolute">
    <parent link="link191"/>
    <child link="link382"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link382">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j383" type="revolute">
    <parent link="link191"/>
    <child link="link383"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link383">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="j384" type="revolute">
    <parent link="link192"/>
    <child link="link384"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <link name="link384">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.333333"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="0.000311111" iyz="0" izz="0.000311111"/>
    </inertial>
  </link>
  <joint name="tip_joint" type="fixed">
    <parent link="link384"/>
    <child link="tip"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
</robot>

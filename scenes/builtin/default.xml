<!-- The built-in default scene: a small rubble-strewn room with a sitting victim, a chair,
     a potted plant and a box, seen from a robot camera at 0.5 m. Labelled bodies follow
     the <class>:<id> convention; named geoms are parts. -->
<mujoco model="mjrescue_default">
  <visual>
    <global offwidth="1024" offheight="768" fovy="41.1"/>
    <quality shadowsize="2048"/>
    <map znear="0.01" zfar="50"/>
  </visual>
  <asset>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.45 0.42 0.38" rgb2="0.35 0.33 0.3" width="256" height="256"/>
    <material name="floor" texture="floor" texrepeat="8 8"/>
    <texture name="wall" type="2d" builtin="flat" mark="random" random="0.05" rgb1="0.75 0.72 0.66" rgb2="0.6 0.6 0.6" markrgb="0.5 0.48 0.45" width="256" height="256"/>
    <material name="wall" texture="wall" texrepeat="3 1"/>
    <material name="skin" rgba="0.85 0.67 0.55 1"/>
    <material name="shirt" rgba="0.2 0.35 0.65 1"/>
    <material name="trousers" rgba="0.25 0.25 0.28 1"/>
    <material name="wood" rgba="0.55 0.36 0.2 1"/>
    <material name="leaf" rgba="0.15 0.4 0.12 1"/>
    <material name="pot" rgba="0.7 0.35 0.2 1"/>
  </asset>
  <worldbody>
    <light name="ceiling" pos="2 0 2.8" dir="0 0 -1" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <light name="fill" pos="-1 2 2" dir="0.5 -0.5 -1" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="floor" type="plane" size="6 6 0.1" material="floor"/>
    <geom name="wall_back" type="box" pos="5 0 1.4" size="0.1 4 1.4" material="wall"/>
    <geom name="wall_left" type="box" pos="2 4 1.4" size="3 0.1 1.4" material="wall"/>
    <geom name="wall_right" type="box" pos="2 -4 1.4" size="3 0.1 1.4" material="wall"/>
    <camera name="robot" pos="0 0 0.5" xyaxes="0 -1 0 -0.1 0 1" fovy="41.1"/>
    <camera name="overview" pos="0 3.5 2.2" xyaxes="-0.8 -0.6 0 0.3 -0.4 0.87"/>

    <body name="victim:1" pos="3 0.4 0" euler="0 0 180">
      <geom name="pelvis" type="box" pos="0 0 0.45" size="0.12 0.17 0.1" material="trousers"/>
      <geom name="chest" type="box" pos="0 0 0.78" size="0.12 0.2 0.23" material="shirt"/>
      <geom name="head" type="sphere" pos="0 0 1.13" size="0.11" material="skin"/>
      <geom name="upper_arm_l" type="capsule" fromto="0.0 0.25 0.98 0 0.27 0.7" size="0.045" material="shirt"/>
      <geom name="lower_arm_l" type="capsule" fromto="0.0 0.27 0.7 0.2 0.27 0.6" size="0.04" material="skin"/>
      <geom name="hand_l" type="sphere" pos="0.25 0.27 0.58" size="0.05" material="skin"/>
      <geom name="upper_arm_r" type="capsule" fromto="0.0 -0.25 0.98 0 -0.27 0.7" size="0.045" material="shirt"/>
      <geom name="lower_arm_r" type="capsule" fromto="0.0 -0.27 0.7 0.2 -0.27 0.6" size="0.04" material="skin"/>
      <geom name="hand_r" type="sphere" pos="0.25 -0.27 0.58" size="0.05" material="skin"/>
      <geom name="thigh_l" type="capsule" fromto="0.0 0.09 0.42 0.4 0.09 0.45" size="0.07" material="trousers"/>
      <geom name="calf_l" type="capsule" fromto="0.4 0.09 0.45 0.4 0.09 0.07" size="0.055" material="trousers"/>
      <geom name="foot_l" type="box" pos="0.47 0.09 0.04" size="0.11 0.045 0.04" material="trousers"/>
      <geom name="thigh_r" type="capsule" fromto="0.0 -0.09 0.42 0.4 -0.09 0.45" size="0.07" material="trousers"/>
      <geom name="calf_r" type="capsule" fromto="0.4 -0.09 0.45 0.4 -0.09 0.07" size="0.055" material="trousers"/>
      <geom name="foot_r" type="box" pos="0.47 -0.09 0.04" size="0.11 0.045 0.04" material="trousers"/>
    </body>
    <body name="chair:1" pos="3.1 -1.3 0" euler="0 0 200">
      <geom name="seat" type="box" pos="0 0 0.45" size="0.22 0.22 0.025" material="wood"/>
      <geom name="back" type="box" pos="0.2 0 0.75" size="0.02 0.22 0.27" material="wood"/>
      <geom type="box" pos="0.19 0.19 0.22" size="0.02 0.02 0.22" material="wood"/>
      <geom type="box" pos="0.19 -0.19 0.22" size="0.02 0.02 0.22" material="wood"/>
      <geom type="box" pos="-0.19 0.19 0.22" size="0.02 0.02 0.22" material="wood"/>
      <geom type="box" pos="-0.19 -0.19 0.22" size="0.02 0.02 0.22" material="wood"/>
    </body>
    <body name="plant:1" pos="4.4 1.8 0">
      <geom name="pot" type="cylinder" pos="0 0 0.15" size="0.14 0.15" material="pot"/>
      <geom name="foliage" type="ellipsoid" pos="0 0 0.6" size="0.3 0.3 0.35" material="leaf"/>
    </body>
    <body name="box:1" pos="2.2 -0.4 0.2">
      <geom type="box" size="0.2 0.25 0.2" rgba="0.6 0.5 0.3 1"/>
    </body>
  </worldbody>
</mujoco>

<!--
  Digit (v3) humanoid for bipednav, written by this project from public facts
  (docs/architecture.md):
  primitive geoms only (capsules, boxes, cylinders, spheres), Digit's kinematic tree, masses
  summing to ~47.8 kg, base (pelvis/torso) 1.0 m above the ground in the zero pose, which is the
  standing pose.

  Frames: base frame x forward, y left, z up (REP-103). Sensor sites use the same convention:
  x = optical axis / forward, y left, z up. The URDF models/digit.urdf describes the same robot
  with the same frames; tests/model checks that both agree on every sensor frame.

  Geom groups and collision bits (see sim/world/collision_bits.hpp):
    group 1: robot collision geoms (contype 1, conaffinity 2): collide with obstacles and walls
             only, never with each other or with the floor; never hit by sensors.
    group 2: robot decoration (no collisions), e.g. sensor housings.
  The world adds group 0 (floor, walls, obstacles), the only group the sensors ray-cast.

  The base is moved kinematically by the walking controller through its free joint; the legs
  and arms are posed by the gait animation. Nothing here is ever integrated dynamically.
-->
<mujoco model="digit">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.005"/>

  <default>
    <default class="robot">
      <geom group="1" contype="1" conaffinity="2" rgba="0.55 0.57 0.6 1"/>
      <joint damping="1" armature="0.01"/>
      <default class="decor">
        <geom group="2" contype="0" conaffinity="0" mass="0" rgba="0.1 0.1 0.12 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base" pos="0 0 1.0" childclass="robot">
      <freejoint name="base_free"/>
      <!-- pelvis (25 kg with the torso) -->
      <geom name="pelvis" type="box" size="0.06 0.13 0.08" mass="10"/>
      <geom name="torso" type="box" pos="0 0 0.25" size="0.11 0.16 0.17" mass="15"/>
      <geom name="lidar_housing" class="decor" type="cylinder" pos="0.025 0 0.475" size="0.052 0.036"/>
      <geom name="depth_front_housing" class="decor" type="box" pos="0.062 0.025 -0.025" size="0.012 0.045 0.012"
            quat="0.92388 0 0.382683 0"/>
      <geom name="depth_rear_housing" class="decor" type="box" pos="0 0.025 -0.025" size="0.012 0.045 0.012"
            quat="0 -0.382683 0 0.92388"/>
      <site name="depth_front" pos="0.062 0.025 -0.025" quat="0.92388 0 0.382683 0" size="0.01"/>
      <site name="depth_rear" pos="0 0.025 -0.025" quat="0 -0.382683 0 0.92388" size="0.01"/>
      <site name="lidar" pos="0.025 0 0.475" size="0.01"/>

      <!-- left leg -->
      <body name="left_hip_roll" pos="0 0.091 0">
        <joint name="left_hip_roll" axis="1 0 0" range="-0.26 0.26"/>
        <geom type="cylinder" size="0.04 0.03" axisangle="0 1 0 1.5708" mass="1.2"/>
        <body name="left_hip_yaw" pos="0 0 -0.04">
          <joint name="left_hip_yaw" axis="0 0 1" range="-0.33 0.33"/>
          <geom type="cylinder" size="0.04 0.025" mass="1.2"/>
          <body name="left_hip_pitch" pos="0 0 -0.06">
            <joint name="left_hip_pitch" axis="0 1 0" range="-1.0 1.0"/>
            <geom type="capsule" fromto="0 0 0 0.089 0 -0.08" size="0.05" mass="2.5"/>
            <body name="left_knee" pos="0.089 0 -0.08">
              <joint name="left_knee" axis="0 1 0" range="-1.2 1.0"/>
              <geom type="capsule" fromto="0 0 0 0.02 0 -0.02" size="0.045" mass="0.8"/>
              <body name="left_shin" pos="0.02 0 -0.02">
                <joint name="left_shin" axis="0 1 0" range="-0.35 0.35"/>
                <geom type="capsule" fromto="0 0 0 -0.258 0 -0.35" size="0.035" mass="1.2"/>
                <body name="left_tarsus" pos="-0.258 0 -0.35">
                  <joint name="left_tarsus" axis="0 1 0" range="-1.0 1.2"/>
                  <geom type="capsule" fromto="0 0 0 0.149 0 -0.38" size="0.03" mass="0.8"/>
                  <body name="left_toe_pitch" pos="0.149 0 -0.38">
                    <joint name="left_toe_pitch" axis="0 1 0" range="-0.8 0.8"/>
                    <geom type="sphere" size="0.025" mass="0.2"/>
                    <body name="left_toe_roll" pos="0 0 0">
                      <joint name="left_toe_roll" axis="1 0 0" range="-0.6 0.6"/>
                      <geom name="left_foot" type="box" pos="0.02 0 -0.05" size="0.11 0.05 0.015" mass="0.4"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- right leg (mirror of the left in y) -->
      <body name="right_hip_roll" pos="0 -0.091 0">
        <joint name="right_hip_roll" axis="1 0 0" range="-0.26 0.26"/>
        <geom type="cylinder" size="0.04 0.03" axisangle="0 1 0 1.5708" mass="1.2"/>
        <body name="right_hip_yaw" pos="0 0 -0.04">
          <joint name="right_hip_yaw" axis="0 0 1" range="-0.33 0.33"/>
          <geom type="cylinder" size="0.04 0.025" mass="1.2"/>
          <body name="right_hip_pitch" pos="0 0 -0.06">
            <joint name="right_hip_pitch" axis="0 1 0" range="-1.0 1.0"/>
            <geom type="capsule" fromto="0 0 0 0.089 0 -0.08" size="0.05" mass="2.5"/>
            <body name="right_knee" pos="0.089 0 -0.08">
              <joint name="right_knee" axis="0 1 0" range="-1.2 1.0"/>
              <geom type="capsule" fromto="0 0 0 0.02 0 -0.02" size="0.045" mass="0.8"/>
              <body name="right_shin" pos="0.02 0 -0.02">
                <joint name="right_shin" axis="0 1 0" range="-0.35 0.35"/>
                <geom type="capsule" fromto="0 0 0 -0.258 0 -0.35" size="0.035" mass="1.2"/>
                <body name="right_tarsus" pos="-0.258 0 -0.35">
                  <joint name="right_tarsus" axis="0 1 0" range="-1.0 1.2"/>
                  <geom type="capsule" fromto="0 0 0 0.149 0 -0.38" size="0.03" mass="0.8"/>
                  <body name="right_toe_pitch" pos="0.149 0 -0.38">
                    <joint name="right_toe_pitch" axis="0 1 0" range="-0.8 0.8"/>
                    <geom type="sphere" size="0.025" mass="0.2"/>
                    <body name="right_toe_roll" pos="0 0 0">
                      <joint name="right_toe_roll" axis="1 0 0" range="-0.6 0.6"/>
                      <geom name="right_foot" type="box" pos="0.02 0 -0.05" size="0.11 0.05 0.015" mass="0.4"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- left arm -->
      <body name="left_shoulder_roll" pos="0 0.2 0.35">
        <joint name="left_shoulder_roll" axis="1 0 0" range="-1.3 1.3"/>
        <geom type="sphere" size="0.045" mass="0.5"/>
        <body name="left_shoulder_pitch" pos="0 0 0">
          <joint name="left_shoulder_pitch" axis="0 1 0" range="-2.5 2.5"/>
          <geom type="sphere" size="0.04" mass="0.5"/>
          <body name="left_shoulder_yaw" pos="0 0 0">
            <joint name="left_shoulder_yaw" axis="0 0 1" range="-1.7 1.7"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.25" size="0.04" mass="1.2"/>
            <body name="left_elbow" pos="0 0 -0.25">
              <joint name="left_elbow" axis="0 1 0" range="-1.3 1.3"/>
              <geom type="capsule" fromto="0 0 0 0.15 0 -0.2" size="0.035" mass="0.9"/>
            </body>
          </body>
        </body>
      </body>

      <!-- right arm -->
      <body name="right_shoulder_roll" pos="0 -0.2 0.35">
        <joint name="right_shoulder_roll" axis="1 0 0" range="-1.3 1.3"/>
        <geom type="sphere" size="0.045" mass="0.5"/>
        <body name="right_shoulder_pitch" pos="0 0 0">
          <joint name="right_shoulder_pitch" axis="0 1 0" range="-2.5 2.5"/>
          <geom type="sphere" size="0.04" mass="0.5"/>
          <body name="right_shoulder_yaw" pos="0 0 0">
            <joint name="right_shoulder_yaw" axis="0 0 1" range="-1.7 1.7"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.25" size="0.04" mass="1.2"/>
            <body name="right_elbow" pos="0 0 -0.25">
              <joint name="right_elbow" axis="0 1 0" range="-1.3 1.3"/>
              <geom type="capsule" fromto="0 0 0 0.15 0 -0.2" size="0.035" mass="0.9"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>

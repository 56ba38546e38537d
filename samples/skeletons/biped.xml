<?xml version="1.0" encoding="UTF-8"?>
<!-- The biped template every avatar body is fitted to and every clip is retargeted onto:
     pelvis, a three-joint spine, neck, head, clavicles, arms, hands with five fingers, legs,
     feet and toes. Each joint is placed from the markers of the avatar (at="marker", or
     between="a b" t="0..1" along the line between two markers; "lateral" shifts a finger
     across the palm by that share of the hand's length, positive toward the thumb).
     See docs/skeleton.md. -->
<biped version="1">
  <joint name="pelvis" at="pelvis"/>
  <joint name="spine_01" parent="pelvis" between="pelvis chest" t="0.35"/>
  <joint name="spine_02" parent="spine_01" between="pelvis chest" t="0.7"/>
  <joint name="spine_03" parent="spine_02" at="chest"/>
  <joint name="neck" parent="spine_03" at="neck"/>
  <joint name="head" parent="neck" at="head"/>
  <joint name="head_end" parent="head" at="head_top" end="true"/>
  <joint name="clavicle_left" parent="spine_03" between="neck shoulder_left" t="0.12"/>
  <joint name="upperarm_left" parent="clavicle_left" at="shoulder_left"/>
  <joint name="forearm_left" parent="upperarm_left" at="elbow_left"/>
  <joint name="hand_left" parent="forearm_left" at="wrist_left"/>
  <joint name="thumb_01_left" parent="hand_left" between="wrist_left fingertip_left" t="0.12" lateral="0.30"/>
  <joint name="thumb_02_left" parent="thumb_01_left" between="wrist_left fingertip_left" t="0.32" lateral="0.30"/>
  <joint name="thumb_03_left" parent="thumb_02_left" between="wrist_left fingertip_left" t="0.52" lateral="0.30"/>
  <joint name="thumb_end_left" parent="thumb_03_left" between="wrist_left fingertip_left" t="0.7" lateral="0.30" end="true"/>
  <joint name="index_01_left" parent="hand_left" between="wrist_left fingertip_left" t="0.45" lateral="0.16"/>
  <joint name="index_02_left" parent="index_01_left" between="wrist_left fingertip_left" t="0.64" lateral="0.16"/>
  <joint name="index_03_left" parent="index_02_left" between="wrist_left fingertip_left" t="0.78" lateral="0.16"/>
  <joint name="index_end_left" parent="index_03_left" between="wrist_left fingertip_left" t="0.9" lateral="0.16" end="true"/>
  <joint name="middle_01_left" parent="hand_left" between="wrist_left fingertip_left" t="0.46" lateral="0.04"/>
  <joint name="middle_02_left" parent="middle_01_left" between="wrist_left fingertip_left" t="0.66" lateral="0.04"/>
  <joint name="middle_03_left" parent="middle_02_left" between="wrist_left fingertip_left" t="0.81" lateral="0.04"/>
  <joint name="middle_end_left" parent="middle_03_left" between="wrist_left fingertip_left" t="0.95" lateral="0.04" end="true"/>
  <joint name="ring_01_left" parent="hand_left" between="wrist_left fingertip_left" t="0.45" lateral="-0.08"/>
  <joint name="ring_02_left" parent="ring_01_left" between="wrist_left fingertip_left" t="0.63" lateral="-0.08"/>
  <joint name="ring_03_left" parent="ring_02_left" between="wrist_left fingertip_left" t="0.77" lateral="-0.08"/>
  <joint name="ring_end_left" parent="ring_03_left" between="wrist_left fingertip_left" t="0.89" lateral="-0.08" end="true"/>
  <joint name="pinky_01_left" parent="hand_left" between="wrist_left fingertip_left" t="0.43" lateral="-0.19"/>
  <joint name="pinky_02_left" parent="pinky_01_left" between="wrist_left fingertip_left" t="0.58" lateral="-0.19"/>
  <joint name="pinky_03_left" parent="pinky_02_left" between="wrist_left fingertip_left" t="0.7" lateral="-0.19"/>
  <joint name="pinky_end_left" parent="pinky_03_left" between="wrist_left fingertip_left" t="0.8" lateral="-0.19" end="true"/>
  <joint name="thigh_left" parent="pelvis" at="hip_left"/>
  <joint name="calf_left" parent="thigh_left" at="knee_left"/>
  <joint name="foot_left" parent="calf_left" at="ankle_left"/>
  <joint name="toes_left" parent="foot_left" at="toe_left"/>
  <joint name="toes_end_left" parent="toes_left" at="toe_tip_left" end="true"/>
  <joint name="clavicle_right" parent="spine_03" between="neck shoulder_right" t="0.12"/>
  <joint name="upperarm_right" parent="clavicle_right" at="shoulder_right"/>
  <joint name="forearm_right" parent="upperarm_right" at="elbow_right"/>
  <joint name="hand_right" parent="forearm_right" at="wrist_right"/>
  <joint name="thumb_01_right" parent="hand_right" between="wrist_right fingertip_right" t="0.12" lateral="0.30"/>
  <joint name="thumb_02_right" parent="thumb_01_right" between="wrist_right fingertip_right" t="0.32" lateral="0.30"/>
  <joint name="thumb_03_right" parent="thumb_02_right" between="wrist_right fingertip_right" t="0.52" lateral="0.30"/>
  <joint name="thumb_end_right" parent="thumb_03_right" between="wrist_right fingertip_right" t="0.7" lateral="0.30" end="true"/>
  <joint name="index_01_right" parent="hand_right" between="wrist_right fingertip_right" t="0.45" lateral="0.16"/>
  <joint name="index_02_right" parent="index_01_right" between="wrist_right fingertip_right" t="0.64" lateral="0.16"/>
  <joint name="index_03_right" parent="index_02_right" between="wrist_right fingertip_right" t="0.78" lateral="0.16"/>
  <joint name="index_end_right" parent="index_03_right" between="wrist_right fingertip_right" t="0.9" lateral="0.16" end="true"/>
  <joint name="middle_01_right" parent="hand_right" between="wrist_right fingertip_right" t="0.46" lateral="0.04"/>
  <joint name="middle_02_right" parent="middle_01_right" between="wrist_right fingertip_right" t="0.66" lateral="0.04"/>
  <joint name="middle_03_right" parent="middle_02_right" between="wrist_right fingertip_right" t="0.81" lateral="0.04"/>
  <joint name="middle_end_right" parent="middle_03_right" between="wrist_right fingertip_right" t="0.95" lateral="0.04" end="true"/>
  <joint name="ring_01_right" parent="hand_right" between="wrist_right fingertip_right" t="0.45" lateral="-0.08"/>
  <joint name="ring_02_right" parent="ring_01_right" between="wrist_right fingertip_right" t="0.63" lateral="-0.08"/>
  <joint name="ring_03_right" parent="ring_02_right" between="wrist_right fingertip_right" t="0.77" lateral="-0.08"/>
  <joint name="ring_end_right" parent="ring_03_right" between="wrist_right fingertip_right" t="0.89" lateral="-0.08" end="true"/>
  <joint name="pinky_01_right" parent="hand_right" between="wrist_right fingertip_right" t="0.43" lateral="-0.19"/>
  <joint name="pinky_02_right" parent="pinky_01_right" between="wrist_right fingertip_right" t="0.58" lateral="-0.19"/>
  <joint name="pinky_03_right" parent="pinky_02_right" between="wrist_right fingertip_right" t="0.7" lateral="-0.19"/>
  <joint name="pinky_end_right" parent="pinky_03_right" between="wrist_right fingertip_right" t="0.8" lateral="-0.19" end="true"/>
  <joint name="thigh_right" parent="pelvis" at="hip_right"/>
  <joint name="calf_right" parent="thigh_right" at="knee_right"/>
  <joint name="foot_right" parent="calf_right" at="ankle_right"/>
  <joint name="toes_right" parent="foot_right" at="toe_right"/>
  <joint name="toes_end_right" parent="toes_right" at="toe_tip_right" end="true"/>
</biped>

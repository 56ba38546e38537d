<?xml version="1.0" encoding="UTF-8"?>
<!-- Idle standing: slow breathing (chest and shoulders rise a little) and a faint sway of the
     weight. The last key equals the first, so the clip loops without a seam. -->
<gesture-clip version="1" name="rest" function="rest" base="poses/standing.xml" intensity="0.2"
              description="idle breathing between gestures">
  <key time="0"/>
  <key time="1.6">
    <joint name="spine_03" rotate="-1.5 0 0"/>
    <joint name="clavicle_left" rotate="0 0 1.5"/>
    <joint name="clavicle_right" rotate="0 0 -1.5"/>
    <joint name="pelvis" rotate="0 0 0.8"/>
    <joint name="head" rotate="1 0 0"/>
  </key>
  <key time="3.2">
    <joint name="pelvis" rotate="0 0 -0.6"/>
  </key>
  <key time="4.0"/>
</gesture-clip>

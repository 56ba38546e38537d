<?xml version="1.0" encoding="UTF-8"?>
<!-- The right index points at the listener: keyed by hand on the biped, relative to the standing pose; the other fingers and the thumb curl into the palm (flex, degrees toward the palm). -->
<gesture-clip version="1" name="point" function="point-addressee" type="deictic" base="poses/standing.xml" intensity="0.8"
              description="the right index points at the listener">
  <phases ready="0.35" strokeStart="0.4" stroke="0.52" strokeEnd="0.9" relax="1.05"/>
  <key time="0"/>
  <key time="0.35">
    <joint name="upperarm_right" rotate="-48 0 -6"/>
    <joint name="forearm_right" rotate="-30 -20 0"/>
    <joint name="middle_01_right" flex="70"/>
    <joint name="middle_02_right" flex="80"/>
    <joint name="middle_03_right" flex="50"/>
    <joint name="ring_01_right" flex="75"/>
    <joint name="ring_02_right" flex="80"/>
    <joint name="ring_03_right" flex="50"/>
    <joint name="pinky_01_right" flex="80"/>
    <joint name="pinky_02_right" flex="80"/>
    <joint name="pinky_03_right" flex="50"/>
    <joint name="thumb_01_right" flex="10"/>
    <joint name="thumb_02_right" flex="25"/>
    <joint name="thumb_03_right" flex="30"/>
  </key>
  <key time="0.52">
    <joint name="upperarm_right" rotate="-62 0 -8"/>
    <joint name="forearm_right" rotate="-12 -20 0"/>
    <joint name="middle_01_right" flex="70"/>
    <joint name="middle_02_right" flex="80"/>
    <joint name="middle_03_right" flex="50"/>
    <joint name="ring_01_right" flex="75"/>
    <joint name="ring_02_right" flex="80"/>
    <joint name="ring_03_right" flex="50"/>
    <joint name="pinky_01_right" flex="80"/>
    <joint name="pinky_02_right" flex="80"/>
    <joint name="pinky_03_right" flex="50"/>
    <joint name="thumb_01_right" flex="10"/>
    <joint name="thumb_02_right" flex="25"/>
    <joint name="thumb_03_right" flex="30"/>
  </key>
  <key time="0.9">
    <joint name="upperarm_right" rotate="-60 0 -8"/>
    <joint name="forearm_right" rotate="-14 -20 0"/>
    <joint name="middle_01_right" flex="70"/>
    <joint name="middle_02_right" flex="80"/>
    <joint name="middle_03_right" flex="50"/>
    <joint name="ring_01_right" flex="75"/>
    <joint name="ring_02_right" flex="80"/>
    <joint name="ring_03_right" flex="50"/>
    <joint name="pinky_01_right" flex="80"/>
    <joint name="pinky_02_right" flex="80"/>
    <joint name="pinky_03_right" flex="50"/>
    <joint name="thumb_01_right" flex="10"/>
    <joint name="thumb_02_right" flex="25"/>
    <joint name="thumb_03_right" flex="30"/>
  </key>
  <key time="1.5"/>
</gesture-clip>

<?xml version="1.0" encoding="UTF-8"?>
<!-- The right index raised before the chest, wagging: keyed by hand on the biped, relative to the standing pose; the other fingers and the thumb curl into the palm (flex, degrees toward the palm). -->
<gesture-clip version="1" name="finger-wag" function="reprimand" type="emblem" base="poses/standing.xml" intensity="0.8"
              description="the right index raised before the chest, wagging">
  <phases ready="0.45" strokeStart="0.5" stroke="0.62" strokeEnd="1.25" relax="1.4"/>
  <key time="0"/>
  <key time="0.45">
    <joint name="upperarm_right" rotate="-35 0 4"/>
    <joint name="forearm_right" rotate="-110 0 -6"/>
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
  <key time="0.62">
    <joint name="upperarm_right" rotate="-35 0 4"/>
    <joint name="forearm_right" rotate="-110 0 -6"/>
    <joint name="hand_right" rotate="0 0 -18"/>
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
  <key time="0.82">
    <joint name="upperarm_right" rotate="-35 0 4"/>
    <joint name="forearm_right" rotate="-110 0 -6"/>
    <joint name="hand_right" rotate="0 0 18"/>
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
  <key time="1.02">
    <joint name="upperarm_right" rotate="-35 0 4"/>
    <joint name="forearm_right" rotate="-110 0 -6"/>
    <joint name="hand_right" rotate="0 0 -18"/>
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
  <key time="1.25">
    <joint name="upperarm_right" rotate="-35 0 4"/>
    <joint name="forearm_right" rotate="-106 0 -6"/>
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
  <key time="1.8"/>
</gesture-clip>

<?xml version="1.0" encoding="UTF-8"?>
<!-- Wave hello with the right hand: keyed by hand on the biped, relative to the standing pose. -->
<gesture-clip version="1" name="wave" function="greeting" type="emblem" base="poses/standing.xml" intensity="0.8"
              description="wave hello with the right hand">
  <phases ready="0.45" strokeStart="0.5" stroke="0.62" strokeEnd="1.3" relax="1.5"/>
  <key time="0"/>
  <key time="0.45">
    <joint name="upperarm_right" rotate="-20 0 -80"/>
    <joint name="forearm_right" rotate="0 0 -80"/>
  </key>
  <key time="0.62">
    <joint name="upperarm_right" rotate="-20 0 -82"/>
    <joint name="forearm_right" rotate="0 0 -100"/>
    <joint name="hand_right" rotate="0 0 -10"/>
  </key>
  <key time="0.82">
    <joint name="upperarm_right" rotate="-20 0 -80"/>
    <joint name="forearm_right" rotate="0 0 -70"/>
    <joint name="hand_right" rotate="0 0 10"/>
  </key>
  <key time="1.02">
    <joint name="upperarm_right" rotate="-20 0 -82"/>
    <joint name="forearm_right" rotate="0 0 -100"/>
    <joint name="hand_right" rotate="0 0 -10"/>
  </key>
  <key time="1.3">
    <joint name="upperarm_right" rotate="-20 0 -78"/>
    <joint name="forearm_right" rotate="0 0 -78"/>
  </key>
  <key time="1.9"/>
</gesture-clip>

<?xml version="1.0" encoding="UTF-8"?>
<!-- Two nods of the head: keyed by hand on the biped, relative to the standing pose. -->
<gesture-clip version="1" name="nod" function="agreement" type="emblem" base="poses/standing.xml" intensity="0.6"
              description="two nods of the head">
  <phases ready="0.15" strokeStart="0.2" stroke="0.3" strokeEnd="0.75" relax="0.85"/>
  <key time="0"/>
  <key time="0.3">
    <joint name="head" rotate="12 0 0"/>
    <joint name="neck" rotate="5 0 0"/>
  </key>
  <key time="0.5">
    <joint name="head" rotate="-2 0 0"/>
  </key>
  <key time="0.7">
    <joint name="head" rotate="10 0 0"/>
    <joint name="neck" rotate="4 0 0"/>
  </key>
  <key time="1.0"/>
</gesture-clip>

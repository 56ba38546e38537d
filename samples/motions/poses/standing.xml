<?xml version="1.0" encoding="UTF-8"?>
<!-- The standing pose every authored gesture starts and ends in: arms down by the sides (the
     mesh is modelled in a wide A-pose), elbows a little bent, hands relaxed. Angles in degrees,
     applied y (twist of a hanging limb), then z (swing sideways), then x (swing forward) about
     the biped's world-aligned joint axes; the avatar faces +z and its left is +x. -->
<pose version="1" name="standing">
  <joint name="clavicle_left" rotate="0 0 -4"/>
  <joint name="clavicle_right" rotate="0 0 4"/>
  <joint name="upperarm_left" rotate="10 0 -38"/>
  <joint name="upperarm_right" rotate="10 0 38"/>
  <joint name="forearm_left" rotate="-12 0 -4"/>
  <joint name="forearm_right" rotate="-12 0 4"/>
  <joint name="hand_left" rotate="0 -20 -6"/>
  <joint name="hand_right" rotate="0 20 6"/>
</pose>

<?xml version="1.0" encoding="UTF-8"?>
<!-- What test_skeleton_mapping expects of each BVH file of the corpus it writes at test time
     (tests/fixtures/bvh_corpus.h: our standing figure in the styles of the exporters named,
     raising its left arm while stepping forward):
     the convention its names are detected as, its up axis and unit, whether its limbs come from
     the hierarchy; or that it is refused, with words the message must hold. -->
<expectations>
  <plays name="mixamo_cm.bvh" convention="mixamo" up="+y" unit="cm"/>
  <plays name="unity_zero_pose.bvh" convention="unity" up="+y" unit="m"/>
  <plays name="makehuman_dm.bvh" convention="makehuman" up="+y" unit="dm"/>
  <plays name="biovision_inches.bvh" convention="biovision" up="+y" unit="inch"/>
  <plays name="rokoko_zup.bvh" convention="rokoko" up="+z" unit="cm"/>
  <plays name="neuron_fingers.bvh" convention="neuron" up="+y" unit="cm"/>
  <plays name="unreal_twist.bvh" convention="unreal" up="+y" unit="cm"/>
  <plays name="anonymous.bvh" up="+y" unit="m" structure="true"/>
  <refused name="legs_only.bvh" text="left arm, right arm, spine to the head"/>
  <refused name="single_chain.bvh" text="left leg"/>
</expectations>

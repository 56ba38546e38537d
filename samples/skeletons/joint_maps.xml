<?xml version="1.0" encoding="UTF-8"?>
<!-- Joint-name maps from the skeletons captured motion comes on to the biped template.
     Retargeting picks the map that names most of a clip's joints (the same name can mean
     different joints in different conventions: CMU's LeftShoulder is a clavicle). -->
<joint-maps version="1">
  <map name="cmu">
    <joint from="Hips" to="pelvis"/>
    <joint from="LowerBack" to="spine_01"/>
    <joint from="Spine" to="spine_02"/>
    <joint from="Spine1" to="spine_03"/>
    <joint from="Neck" to="neck"/>
    <joint from="Head" to="head"/>
    <joint from="LeftShoulder" to="clavicle_left"/>
    <joint from="LeftArm" to="upperarm_left"/>
    <joint from="LeftForeArm" to="forearm_left"/>
    <joint from="LeftHand" to="hand_left"/>
    <joint from="RightShoulder" to="clavicle_right"/>
    <joint from="RightArm" to="upperarm_right"/>
    <joint from="RightForeArm" to="forearm_right"/>
    <joint from="RightHand" to="hand_right"/>
    <joint from="LeftUpLeg" to="thigh_left"/>
    <joint from="LeftLeg" to="calf_left"/>
    <joint from="LeftFoot" to="foot_left"/>
    <joint from="LeftToeBase" to="toes_left"/>
    <joint from="RightUpLeg" to="thigh_right"/>
    <joint from="RightLeg" to="calf_right"/>
    <joint from="RightFoot" to="foot_right"/>
    <joint from="RightToeBase" to="toes_right"/>
  </map>
  <map name="collar-shoulder-elbow">
    <joint from="Hips" to="pelvis"/>
    <joint from="Ab" to="spine_01"/>
    <joint from="Chest" to="spine_03"/>
    <joint from="Neck" to="neck"/>
    <joint from="Head" to="head"/>
    <joint from="LeftCollar" to="clavicle_left"/>
    <joint from="LeftShoulder" to="upperarm_left"/>
    <joint from="LeftElbow" to="forearm_left"/>
    <joint from="LeftWrist" to="hand_left"/>
    <joint from="RightCollar" to="clavicle_right"/>
    <joint from="RightShoulder" to="upperarm_right"/>
    <joint from="RightElbow" to="forearm_right"/>
    <joint from="RightWrist" to="hand_right"/>
    <joint from="LeftHip" to="thigh_left"/>
    <joint from="LeftKnee" to="calf_left"/>
    <joint from="LeftAnkle" to="foot_left"/>
    <joint from="LeftToes" to="toes_left"/>
    <joint from="RightHip" to="thigh_right"/>
    <joint from="RightKnee" to="calf_right"/>
    <joint from="RightAnkle" to="foot_right"/>
    <joint from="RightToes" to="toes_right"/>
  </map>
  <map name="mixamo">
    <joint from="mixamorig:Hips" to="pelvis"/>
    <joint from="mixamorig:Spine" to="spine_01"/>
    <joint from="mixamorig:Spine1" to="spine_02"/>
    <joint from="mixamorig:Spine2" to="spine_03"/>
    <joint from="mixamorig:Neck" to="neck"/>
    <joint from="mixamorig:Head" to="head"/>
    <joint from="mixamorig:LeftShoulder" to="clavicle_left"/>
    <joint from="mixamorig:LeftArm" to="upperarm_left"/>
    <joint from="mixamorig:LeftForeArm" to="forearm_left"/>
    <joint from="mixamorig:LeftHand" to="hand_left"/>
    <joint from="mixamorig:RightShoulder" to="clavicle_right"/>
    <joint from="mixamorig:RightArm" to="upperarm_right"/>
    <joint from="mixamorig:RightForeArm" to="forearm_right"/>
    <joint from="mixamorig:RightHand" to="hand_right"/>
    <joint from="mixamorig:LeftUpLeg" to="thigh_left"/>
    <joint from="mixamorig:LeftLeg" to="calf_left"/>
    <joint from="mixamorig:LeftFoot" to="foot_left"/>
    <joint from="mixamorig:LeftToeBase" to="toes_left"/>
    <joint from="mixamorig:RightUpLeg" to="thigh_right"/>
    <joint from="mixamorig:RightLeg" to="calf_right"/>
    <joint from="mixamorig:RightFoot" to="foot_right"/>
    <joint from="mixamorig:RightToeBase" to="toes_right"/>
  </map>
  <!-- The biped itself (motion spliced from a motion database, exported as BVH): every joint
       to itself. -->
  <map name="biped">
    <joint from="pelvis" to="pelvis"/>
    <joint from="spine_01" to="spine_01"/>
    <joint from="spine_02" to="spine_02"/>
    <joint from="spine_03" to="spine_03"/>
    <joint from="neck" to="neck"/>
    <joint from="head" to="head"/>
    <joint from="clavicle_left" to="clavicle_left"/>
    <joint from="upperarm_left" to="upperarm_left"/>
    <joint from="forearm_left" to="forearm_left"/>
    <joint from="hand_left" to="hand_left"/>
    <joint from="thumb_01_left" to="thumb_01_left"/>
    <joint from="thumb_02_left" to="thumb_02_left"/>
    <joint from="thumb_03_left" to="thumb_03_left"/>
    <joint from="index_01_left" to="index_01_left"/>
    <joint from="index_02_left" to="index_02_left"/>
    <joint from="index_03_left" to="index_03_left"/>
    <joint from="middle_01_left" to="middle_01_left"/>
    <joint from="middle_02_left" to="middle_02_left"/>
    <joint from="middle_03_left" to="middle_03_left"/>
    <joint from="ring_01_left" to="ring_01_left"/>
    <joint from="ring_02_left" to="ring_02_left"/>
    <joint from="ring_03_left" to="ring_03_left"/>
    <joint from="pinky_01_left" to="pinky_01_left"/>
    <joint from="pinky_02_left" to="pinky_02_left"/>
    <joint from="pinky_03_left" to="pinky_03_left"/>
    <joint from="thigh_left" to="thigh_left"/>
    <joint from="calf_left" to="calf_left"/>
    <joint from="foot_left" to="foot_left"/>
    <joint from="toes_left" to="toes_left"/>
    <joint from="clavicle_right" to="clavicle_right"/>
    <joint from="upperarm_right" to="upperarm_right"/>
    <joint from="forearm_right" to="forearm_right"/>
    <joint from="hand_right" to="hand_right"/>
    <joint from="thumb_01_right" to="thumb_01_right"/>
    <joint from="thumb_02_right" to="thumb_02_right"/>
    <joint from="thumb_03_right" to="thumb_03_right"/>
    <joint from="index_01_right" to="index_01_right"/>
    <joint from="index_02_right" to="index_02_right"/>
    <joint from="index_03_right" to="index_03_right"/>
    <joint from="middle_01_right" to="middle_01_right"/>
    <joint from="middle_02_right" to="middle_02_right"/>
    <joint from="middle_03_right" to="middle_03_right"/>
    <joint from="ring_01_right" to="ring_01_right"/>
    <joint from="ring_02_right" to="ring_02_right"/>
    <joint from="ring_03_right" to="ring_03_right"/>
    <joint from="pinky_01_right" to="pinky_01_right"/>
    <joint from="pinky_02_right" to="pinky_02_right"/>
    <joint from="pinky_03_right" to="pinky_03_right"/>
    <joint from="thigh_right" to="thigh_right"/>
    <joint from="calf_right" to="calf_right"/>
    <joint from="foot_right" to="foot_right"/>
    <joint from="toes_right" to="toes_right"/>
  </map>
</joint-maps>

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
</joint-maps>

<?xml version="1.0" encoding="UTF-8"?>
<!-- The MakeHuman sample avatar on the human mesh of Debian's assimp-testmodels
     (Collada/human.zae: a 1.66 m adult in A-pose, metres, Y up, facing +z).
     The file is found through the data search path; see docs/avatar-description.md. -->
<avatar name="MakeHuman" version="1" units="metre" up="+y" forward="+z">
  <materials>
    <!-- Skin: a warm mid tone with a wrapped diffuse for soft light past the terminator. -->
    <material id="skin" diffuse="0.80 0.60 0.50" specular="0.22 0.20 0.19" shininess="24" wrap="0.35"/>
    <!-- The inside of the mouth: dark, slightly red, barely glossy. -->
    <!-- The lips' red: a little darker and redder than the skin, as the vermilion is. -->
    <material id="lips" diffuse="0.74 0.46 0.42" specular="0.25 0.20 0.20" shininess="30" wrap="0.35"/>
    <!-- Eyebrows painted on the skin: without them a bald mesh hides what the brows do. -->
    <material id="eyebrow" diffuse="0.23 0.15 0.10" specular="0.05 0.05 0.05" shininess="8" wrap="0.2"/>
    <!-- Teeth and tongue live in the mouth's shadow; occlusion="0.45" keeps them from going black. -->
    <material id="teeth" diffuse="0.93 0.90 0.82" specular="0.35 0.35 0.33" shininess="40" wrap="0.2" occlusion="0.45"/>
    <material id="tongue" diffuse="0.78 0.38 0.38" specular="0.30 0.22 0.22" shininess="30" wrap="0.3" occlusion="0.55"/>
    <!-- Clothes: a cotton shirt and wool trousers, matte, their light wrapping softly. -->
    <material id="shirt" diffuse="0.34 0.45 0.58" specular="0.06 0.06 0.07" shininess="6" wrap="0.5"/>
    <material id="trousers" diffuse="0.17 0.18 0.21" specular="0.05 0.05 0.05" shininess="6" wrap="0.45"/>
    <material id="mouth-interior" diffuse="0.10 0.03 0.03" specular="0.0 0.0 0.0" shininess="4" wrap="0"/>
    <!-- A wool scarf: warm red, matte, its light wrapping deep into the weave. -->
    <material id="scarf" diffuse="0.58 0.16 0.13" specular="0.05 0.04 0.04" shininess="6" wrap="0.55"/>
    <!-- Hair: dark brown, a faint sheen along the strands, light wrapping through it. -->
    <material id="hair" diffuse="0.09 0.055 0.035" specular="0.12 0.10 0.08" shininess="28" wrap="0.5"/>
  </materials>

  <part name="body" kind="body">
    <mesh id="skin" src="Collada/human.zae" object="human-base" material="skin"/>
    <!-- Clothes made from the skin itself (docs/avatar-description.md, <garment>): shells over
         body regions, skinned with the body. A short-sleeved shirt from the neck to the hips,
         over trousers from the waist to the ankles. -->
    <garment id="trousers" mesh="skin" material="trousers" offset="0.005">
      <box min="-0.30 0.075 -0.25" max="0.30 0.975 0.25" falloff="0.03"/>
      <exclude><box min="-0.60 0.75 -0.3" max="-0.24 1.3 0.4"/></exclude>
      <exclude><box min="0.24 0.75 -0.3" max="0.60 1.3 0.4"/></exclude>
    </garment>
    <garment id="shirt" mesh="skin" material="shirt" offset="0.008">
      <box min="-0.60 0.90 -0.25" max="0.60 1.405 0.25" falloff="0.03"/>
      <exclude><box min="-0.70 0.7 -0.3" max="-0.255 1.5 0.4" falloff="0.03"/></exclude>
      <exclude><box min="0.255 0.7 -0.3" max="0.70 1.5 0.4" falloff="0.03"/></exclude>
      <!-- the neckline: a shallow curve at the front, higher at the back -->
      <exclude><ellipsoid center="0 1.415 0.07" radii="0.075 0.045 0.06" falloff="0.02"/></exclude>
    </garment>
    <!-- The biped fitted to the mesh; `avatara rig` writes the markers it is fitted to. The
         eyes and the mouth's parts ride on the head (the jaw turns the lower ones inside it). -->
    <skeleton template="../../skeletons/biped.xml" joint-maps="../../skeletons/joint_maps.xml" mesh="skin">
      <attach mesh="eyes" joint="head" eyes="true"/>
      <attach mesh="teeth_upper" joint="head"/>
      <attach mesh="teeth_lower" joint="head"/>
      <attach mesh="tongue" joint="head"/>
      <attach mesh="hair" joint="head"/>
      <marker name="ankle_left" position="0.1879 0.0474 0.0341"/>
      <marker name="ankle_right" position="-0.1879 0.0474 0.0341"/>
      <marker name="chest" position="0.0000 1.2001 0.1061"/>
      <marker name="chin" position="0.0000 1.4782 0.1494"/>
      <marker name="elbow_left" position="0.3288 1.1543 0.0524"/>
      <marker name="elbow_right" position="-0.3288 1.1543 0.0524"/>
      <marker name="fingertip_left" position="0.5258 0.8891 0.2765"/>
      <marker name="fingertip_right" position="-0.5258 0.8891 0.2765"/>
      <marker name="head" position="0.0000 1.4977 0.0341"/>
      <marker name="head_top" position="0.0000 1.6599 0.0341"/>
      <marker name="hip_left" position="0.0842 0.8468 0.0369"/>
      <marker name="hip_right" position="-0.0842 0.8468 0.0369"/>
      <marker name="index_01_left" position="0.4806 0.9666 0.2778"/>
      <marker name="index_01_right" position="-0.4806 0.9666 0.2778"/>
      <marker name="index_02_left" position="0.4957 0.9327 0.2921"/>
      <marker name="index_02_right" position="-0.4957 0.9327 0.2921"/>
      <marker name="index_03_left" position="0.5048 0.9123 0.3006"/>
      <marker name="index_03_right" position="-0.5048 0.9123 0.3006"/>
      <marker name="index_end_left" position="0.5108 0.8987 0.3063"/>
      <marker name="index_end_right" position="-0.5108 0.8987 0.3063"/>
      <marker name="knee_left" position="0.1473 0.4747 0.0283"/>
      <marker name="knee_right" position="-0.1473 0.4747 0.0283"/>
      <marker name="middle_01_left" position="0.4942 0.9593 0.2545"/>
      <marker name="middle_01_right" position="-0.4942 0.9593 0.2545"/>
      <marker name="middle_02_left" position="0.5089 0.9244 0.2662"/>
      <marker name="middle_02_right" position="-0.5089 0.9244 0.2662"/>
      <marker name="middle_03_left" position="0.5177 0.9035 0.2733"/>
      <marker name="middle_03_right" position="-0.5177 0.9035 0.2733"/>
      <marker name="middle_end_left" position="0.5235 0.8895 0.2780"/>
      <marker name="middle_end_right" position="-0.5235 0.8895 0.2780"/>
      <marker name="neck" position="0.0000 1.4064 0.0208"/>
      <marker name="pelvis" position="0.0000 0.8634 0.0169"/>
      <marker name="pinky_01_left" position="0.4998 0.9529 0.2157"/>
      <marker name="pinky_01_right" position="-0.4998 0.9529 0.2157"/>
      <marker name="pinky_02_left" position="0.5086 0.9253 0.2286"/>
      <marker name="pinky_02_right" position="-0.5086 0.9253 0.2286"/>
      <marker name="pinky_03_left" position="0.5139 0.9087 0.2362"/>
      <marker name="pinky_03_right" position="-0.5139 0.9087 0.2362"/>
      <marker name="pinky_end_left" position="0.5174 0.8977 0.2414"/>
      <marker name="pinky_end_right" position="-0.5174 0.8977 0.2414"/>
      <marker name="ring_01_left" position="0.5006 0.9561 0.2362"/>
      <marker name="ring_01_right" position="-0.5006 0.9561 0.2362"/>
      <marker name="ring_02_left" position="0.5084 0.9295 0.2430"/>
      <marker name="ring_02_right" position="-0.5084 0.9295 0.2430"/>
      <marker name="ring_03_left" position="0.5130 0.9135 0.2471"/>
      <marker name="ring_03_right" position="-0.5130 0.9135 0.2471"/>
      <marker name="ring_end_left" position="0.5161 0.9029 0.2498"/>
      <marker name="ring_end_right" position="-0.5161 0.9029 0.2498"/>
      <marker name="shoulder_left" position="0.1908 1.3258 0.0208"/>
      <marker name="shoulder_right" position="-0.1908 1.3258 0.0208"/>
      <marker name="thumb_01_left" position="0.4510 0.9816 0.2572"/>
      <marker name="thumb_01_right" position="-0.4510 0.9816 0.2572"/>
      <marker name="thumb_02_left" position="0.4506 0.9589 0.3013"/>
      <marker name="thumb_02_right" position="-0.4506 0.9589 0.3013"/>
      <marker name="thumb_03_left" position="0.4741 0.9435 0.3139"/>
      <marker name="thumb_03_right" position="-0.4741 0.9435 0.3139"/>
      <marker name="thumb_end_left" position="0.4898 0.9333 0.3224"/>
      <marker name="thumb_end_right" position="-0.4898 0.9333 0.3224"/>
      <marker name="toe_left" position="0.1665 0.0178 0.1574"/>
      <marker name="toe_right" position="-0.1665 0.0178 0.1574"/>
      <marker name="toe_tip_left" position="0.1581 0.0148 0.2054"/>
      <marker name="toe_tip_right" position="-0.1581 0.0148 0.2054"/>
      <marker name="wrist_left" position="0.4515 1.0043 0.2132"/>
      <marker name="wrist_right" position="-0.4515 1.0043 0.2132"/>
    </skeleton>
  </part>

  <part name="head" kind="head">
    <!-- No material: the eyes keep the file's Eye_brown with its brown_eye.png texture, graded from
         its red-brown to a human brown (hue toward yellow by 20°, a quarter less saturated). -->
    <mesh id="eyes" src="Collada/human.zae" object="human-highpolyeyes" hue="20" saturation="0.75"/>

    <!-- The motion model of the head: muscles, jaw and eyelids, and what they mean. -->
    <face muscles="face/muscles.xml" action-units="face/action_units.xml"
          expressions="face/expressions.xml" visemes="face/visemes.xml"/>
    <!-- What espeak-ng's phonemes look like on this face, per language. -->
    <phonemes language="en" src="../../speech/phonemes_en.xml"/>
    <phonemes language="zh" src="../../speech/phonemes_zh.xml"/>
    <!-- What the English recogniser's phones (ARPAbet) look like, for recorded speech. -->
    <phonemes language="en" alphabet="arpabet" src="../../speech/phonemes_en_arpabet.xml"/>
    <!-- The frame classifier for recordings without a transcript (make train). -->
    <viseme-classifier language="en" src="../../speech/visemes_en.model"/>
    <viseme-classifier language="zh" src="../../speech/visemes_zh.model"/>
    <!-- Gestures, nods and brow raises for words a script leaves untagged. -->
    <behaviour-rules language="en" src="../../speech/behaviour_rules_en.xml"/>
    <behaviour-rules language="zh" src="../../speech/behaviour_rules_zh.xml"/>
    <!-- Chinese characters are read as tone-numbered pinyin for the Mandarin voice: readings
         from Rime Terra Pinyin, words and their frequencies from Rime Pinyin Simp (Debian:
         rime-data-terra-pinyin, rime-data-pinyin-simp; /usr/share/rime-data). -->
    <reading language="zh" src="terra_pinyin.dict.yaml" words="pinyin_simp.dict.yaml"/>

    <!-- The head down to the upper neck. -->
    <region id="head" mesh="skin">
      <box min="-0.12 1.445 -0.14" max="0.12 1.70 0.22" falloff="0.03"/>
    </region>
    <!-- The vermilion of both lips: an ellipse around the mouth line, thinning to the corners
         (before the mouth's inside, whose dark paint wins on the lips' lining). -->
    <region id="lips" mesh="skin" material="lips">
      <ellipsoid center="0 1.4866 0.140" radii="0.0225 0.0065 0.016" falloff="0.0015"/>
      <halfspace point="0 0 0.1415" normal="0 0 -1"/>
      <facing direction="0 0 1" min-cosine="0.1"/>
    </region>
    <!-- The mouth cavity behind the lips: inside the mouth's ellipsoid and behind the lip line. -->
    <region id="mouth_interior" mesh="skin" material="mouth-interior">
      <ellipsoid center="0 1.487 0.116" radii="0.0235 0.019 0.034"/>
      <halfspace point="0 0 0.1432" normal="0 0 1"/>
    </region>

    <!-- Eyebrows, painted per pixel from their shapes (render/region_paint.h): the band
         between two ellipses — the upper edge arching to its height two thirds out, the lower
         one rising to meet it at the tail — 7.5 mm deep by the nose, 6 at the arch, thinning
         to nothing at the temple; cut blunt at the nose and fading as the brow ridge turns. -->
    <region id="eyebrow_left" mesh="skin" material="eyebrow">
      <include>
        <ellipsoid center="0.034 1.5575 0.12" radii="0.038 0.020 0.05" falloff="0.0015"/>
        <halfspace point="0.012 0 0" normal="-1 0 0" falloff="0.003"/>
        <halfspace point="0 1.565 0" normal="0 -1 0"/>
        <halfspace point="0 0 0.110" normal="0 0 -1" falloff="0.008"/>
      </include>
      <exclude><ellipsoid center="0.048 1.5560 0.12" radii="0.048 0.016 0.05" falloff="0.0012"/></exclude>
    </region>
    <region id="eyebrow_right" mesh="skin" material="eyebrow">
      <include>
        <ellipsoid center="-0.034 1.5575 0.12" radii="0.038 0.020 0.05" falloff="0.0015"/>
        <halfspace point="-0.012 0 0" normal="1 0 0" falloff="0.003"/>
        <halfspace point="0 1.565 0" normal="0 -1 0"/>
        <halfspace point="0 0 0.110" normal="0 0 -1" falloff="0.008"/>
      </include>
      <exclude><ellipsoid center="-0.048 1.5560 0.12" radii="0.048 0.016 0.05" falloff="0.0012"/></exclude>
    </region>

    <landmark name="mouth_corner_left" mesh="skin" near="0.0215 1.486 0.137"/>
    <landmark name="mouth_corner_right" mesh="skin" near="-0.0215 1.486 0.137"/>
    <landmark name="nose_tip" mesh="skin" near="0 1.517 0.160"/>
    <landmark name="chin" mesh="skin" near="0 1.464 0.142"/>
    <landmark name="upper_lip_center" mesh="skin" near="0 1.4878 0.1469"/>
    <landmark name="lower_lip_center" mesh="skin" near="0 1.4860 0.1477"/>
    <!-- The biting edge of the upper central incisors, where f and v put the lower lip. -->
    <landmark name="upper_incisor_edge" mesh="teeth_upper" near="0 1.4877 0.1398"/>
    <landmark name="upper_lid_left" mesh="skin" near="0.0293 1.5565 0.1340"/>
    <landmark name="lower_lid_left" mesh="skin" near="0.0294 1.5486 0.1334"/>
    <landmark name="upper_lid_right" mesh="skin" near="-0.0293 1.5565 0.1340"/>
    <landmark name="lower_lid_right" mesh="skin" near="-0.0294 1.5486 0.1334"/>
    <landmark name="eye_center_left" position="0.0288 1.554 0.117"/>
    <landmark name="eye_center_right" position="-0.0288 1.554 0.117"/>
  </part>

  <!-- Short hair grown from the scalp (docs/avatar-description.md, <hair>): ribbons rooted
       above a hairline running from the forehead down to the nape, falling under their weight;
       the first fifth of each strand rides on the head, the rest swings (runtime/physics). -->
  <part name="hair" kind="accessory">
    <hair id="hair" mesh="skin" material="hair" strands="1200" segments="5" length="0.07" width="0.0075" droop="0.35"
          seed="7" static="0.4" damping="0.04">
      <box min="-0.12 1.45 -0.14" max="0.12 1.76 0.16"/>
      <halfspace point="0 1.622 0.095" normal="0 -0.839 0.544" falloff="0.006"/>
    </hair>
    <!-- The scalp under it painted the hair's colour, so that the skin does not show between strands. -->
    <region id="scalp" mesh="skin" material="hair">
      <box min="-0.12 1.45 -0.14" max="0.12 1.76 0.16"/>
      <halfspace point="0 1.618 0.092" normal="0 -0.839 0.544" falloff="0.004"/>
    </region>
  </part>

  <!-- A scarf wound once round the neck, its ends down the chest (docs/avatar-description.md,
       <scarf>): the band and the ends' tops carried with the body, the rest of the ends swinging. -->
  <part name="scarf" kind="accessory">
    <scarf id="scarf" mesh="skin" material="scarf" neck="0 1.425 0.025" height="0.045" offset="0.013"
           length="0.30" width="0.065" spread="0.038" rows="12" columns="4" static="0.1" shape="1e-5" damping="0.1"/>
  </part>

  <!-- The mesh has no teeth or tongue; these simple ones (accessories/make_mouth_parts.py)
       stand in the mouth's opening. The jaw turns the lower teeth and the tongue. -->
  <part name="mouth" kind="accessory">
    <mesh id="teeth_upper" src="accessories/teeth.obj" object="teeth_upper" material="teeth"/>
    <mesh id="teeth_lower" src="accessories/teeth.obj" object="teeth_lower" material="teeth"/>
    <mesh id="tongue" src="accessories/tongue.obj" material="tongue"/>
  </part>
</avatar>

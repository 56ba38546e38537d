<?xml version="1.0" encoding="UTF-8"?>
<!-- Muscle layout of the MakeHuman head (metres, Y up, facing +z; the avatar's left is +x).
     The paper's 26 linear muscles as 13 left muscles mirrored to the right, orbicularis oris
     as a sphincter, the jaw and both upper eyelids. Waters places V1 on bone and V2 in the
     skin; Rs is about |V1V2| so the strongest pull is at the insertion, Rf beyond it.
     Angles in degrees, lengths in metres. See docs/muscle-layout.md. -->
<muscle-layout version="1" mesh="skin" symmetry-x="0">

  <!-- Regions restricting what may move. -->
  <region name="brow_left">
    <box min="0.0 1.561 0.06" max="0.085 1.66 0.17" falloff="0.006"/>
  </region>
  <!-- Above the mouth line: the upper lip and cheeks, never the lower lip. The two lips touch:
       at the contact the upper lip faces down and the lower lip up. -->
  <region name="upper_face">
    <include><halfspace point="0 1.4867 0" normal="0 -1 0"/></include>
    <include>
      <box min="-0.035 1.4845 0.10" max="0.035 1.4867 0.17"/>
      <facing direction="0 -1 0" min-cosine="0.2"/>
    </include>
  </region>
  <region name="lower_face">
    <include><halfspace point="0 1.4845 0" normal="0 1 0"/></include>
    <include>
      <box min="-0.035 1.4845 0.10" max="0.035 1.489 0.17"/>
      <facing direction="0 1 0" min-cosine="0.2"/>
    </include>
  </region>
  <!-- The jaw carries the chin, the lower lip and the lower cheeks; it fades into the cheeks
       and neck, but stops sharply at the lips. -->
  <region name="jaw">
    <include>
      <ellipsoid center="0 1.452 0.055" radii="0.072 0.058 0.105" falloff="0.02"/>
      <halfspace point="0 1.4862 0" normal="0 1 0" falloff="0.02"/>
    </include>
    <!-- The upper lip never follows the jaw; the exclusion fades out sideways into the cheeks
         so that no seam opens there. -->
    <exclude>
      <halfspace point="0 1.4867 0" normal="0 -1 0"/>
      <ellipsoid center="0 1.497 0.13" radii="0.024 0.03 0.05" falloff="0.02"/>
    </exclude>
    <exclude>
      <box min="-0.035 1.4845 0.095" max="0.035 1.4867 0.18"/>
      <facing direction="0 -1 0" min-cosine="0.2"/>
    </exclude>
    <!-- The mouth corners hold, so the lips open into an oval rather than a box. -->
    <exclude><sphere center="0.0215 1.486 0.137" radius="0.002" falloff="0.014"/></exclude>
    <exclude><sphere center="-0.0215 1.486 0.137" radius="0.002" falloff="0.014"/></exclude>
  </region>
  <!-- The lining of the mouth's shallow pocket, behind the lips' contact. -->
  <region name="mouth_pocket">
    <ellipsoid center="0 1.487 0.120" radii="0.0225 0.020 0.0245" falloff="0.002"/>
    <halfspace point="0 0 0.1445" normal="0 0 1"/>
  </region>
  <!-- The lower lip's red and the skin just below it, fading toward the corners and the chin:
       what the lip rotator tucks under the upper teeth for f and v. -->
  <region name="lower_lip">
    <include>
      <ellipsoid center="0 1.4835 0.142" radii="0.024 0.0075 0.020" falloff="0.006"/>
      <halfspace point="0 1.4862 0" normal="0 1 0"/>
    </include>
    <include>
      <box min="-0.030 1.4845 0.10" max="0.030 1.489 0.17"/>
      <facing direction="0 1 0" min-cosine="0.2"/>
    </include>
  </region>
  <!-- The upper lip's red and the skin just above it, fading toward the corners and the nose:
       what the upper lip rotator lifts off the teeth. -->
  <region name="upper_lip">
    <include>
      <ellipsoid center="0 1.4895 0.145" radii="0.017 0.0075 0.020" falloff="0.008"/>
      <halfspace point="0 1.4867 0" normal="0 -1 0"/>
    </include>
    <include>
      <box min="-0.030 1.4845 0.10" max="0.030 1.4867 0.17"/>
      <facing direction="0 -1 0" min-cosine="0.2"/>
    </include>
  </region>
  <region name="lips">
    <ellipsoid center="0 1.4866 0.13" radii="0.036 0.024 0.03" falloff="0.008"/>
  </region>
  <!-- The upper lid: skin over the eyeball above the eye's centre, full at the lid margin and
       fading toward the brow crease. -->
  <region name="upper_lid_left">
    <sphere center="0.0288 1.554 0.117" radius="0.0215" falloff="0.003"/>
    <halfspace point="0 1.5553 0" normal="0 -1 0" falloff="0.0012"/>
    <halfspace point="0 1.5600 0" normal="0 1 0" falloff="0.010"/>
    <halfspace point="0 0 0.118" normal="0 0 -1"/>
  </region>

  <!-- Brow muscles. -->
  <linear name="frontalis_inner_left" side="left" mirror="frontalis_inner_right"
          attachment="0.016 1.632 0.106" insertion="0.013 1.578 0.142"
          zone-angle="28" inner-radius="0.060" outer-radius="0.082" elasticity="0.0065" region="brow_left"/>
  <linear name="frontalis_major_left" side="left" mirror="frontalis_major_right"
          attachment="0.032 1.636 0.096" insertion="0.032 1.580 0.137"
          zone-angle="26" inner-radius="0.066" outer-radius="0.088" elasticity="0.0060" region="brow_left"/>
  <linear name="frontalis_outer_left" side="left" mirror="frontalis_outer_right"
          attachment="0.050 1.626 0.086" insertion="0.050 1.575 0.127"
          zone-angle="26" inner-radius="0.062" outer-radius="0.084" elasticity="0.0060" region="brow_left"/>
  <linear name="secondary_frontalis_left" side="left" mirror="secondary_frontalis_right"
          attachment="0.064 1.604 0.090" insertion="0.060 1.568 0.116"
          zone-angle="30" inner-radius="0.042" outer-radius="0.060" elasticity="0.0045" region="brow_left"/>
  <linear name="lateral_corrugator_left" side="left" mirror="lateral_corrugator_right"
          attachment="0.004 1.557 0.136" insertion="0.026 1.578 0.140"
          zone-angle="32" inner-radius="0.030" outer-radius="0.045" elasticity="0.0075" region="brow_left"/>

  <!-- Nose and upper lip. -->
  <linear name="levator_labii_alaeque_nasi_left" side="left" mirror="levator_labii_alaeque_nasi_right"
          attachment="0.011 1.549 0.133" insertion="0.016 1.506 0.148"
          zone-angle="26" inner-radius="0.043" outer-radius="0.058" elasticity="0.0045" region="upper_face"/>
  <linear name="levator_labii_superioris_left" side="left" mirror="levator_labii_superioris_right"
          attachment="0.026 1.534 0.126" insertion="0.012 1.496 0.150"
          zone-angle="24" inner-radius="0.042" outer-radius="0.056" elasticity="0.0045" region="upper_face"/>
  <linear name="zygomatic_minor_left" side="left" mirror="zygomatic_minor_right"
          attachment="0.044 1.529 0.122" insertion="0.016 1.494 0.148"
          zone-angle="22" inner-radius="0.044" outer-radius="0.058" elasticity="0.0040" region="upper_face"/>

  <!-- The mouth corners. -->
  <linear name="zygomatic_major_left" side="left" mirror="zygomatic_major_right"
          attachment="0.058 1.535 0.110" insertion="0.0215 1.486 0.139"
          zone-angle="26" inner-radius="0.064" outer-radius="0.086" elasticity="0.0110"/>
  <linear name="risorius_left" side="left" mirror="risorius_right"
          attachment="0.062 1.480 0.090" insertion="0.0215 1.486 0.139"
          zone-angle="24" inner-radius="0.062" outer-radius="0.080" elasticity="0.0060"/>
  <linear name="depressor_anguli_oris_left" side="left" mirror="depressor_anguli_oris_right"
          attachment="0.036 1.453 0.118" insertion="0.0215 1.485 0.139"
          zone-angle="26" inner-radius="0.036" outer-radius="0.052" elasticity="0.0060"/>

  <!-- Lower lip and chin. -->
  <linear name="depressor_labii_inferioris_left" side="left" mirror="depressor_labii_inferioris_right"
          attachment="0.018 1.457 0.132" insertion="0.010 1.479 0.147"
          zone-angle="26" inner-radius="0.024" outer-radius="0.036" elasticity="0.0045" region="lower_face"/>
  <linear name="mentalis_left" side="left" mirror="mentalis_right"
          attachment="0.006 1.474 0.138" insertion="0.006 1.459 0.142"
          zone-angle="34" inner-radius="0.016" outer-radius="0.026" elasticity="0.0030" region="lower_face"/>

  <!-- Orbicularis oris: pucker and lip press. -->
  <sphincter name="orbicularis_oris" center="0 1.4866 0.14" semi-axes="0.040 0.024"
             elasticity="0.55" push="0.006" region="lips"/>

  <!-- The lower lip turns about a line below it, at the fold above the chin: at a negative
       angle its top comes up and back against the upper incisors (f, v). Before the jaw, so
       the tucked lip rides on the opening jaw. -->
  <!-- The upper lip turns about a line far behind it at its own height: at a negative angle it
       lifts straight up off the upper teeth, showing them (f, v, s, open vowels). -->
  <lip name="upper_lip" pivot="0 1.4885 0.100" min-angle="-8" max-angle="2">
    <turn mesh="skin" region="upper_lip"/>
  </lip>
  <lip name="lower_lip" pivot="0 1.473 0.136" min-angle="-30" max-angle="10">
    <turn mesh="skin" region="lower_lip"/>
  </lip>

  <!-- The tongue turns about its root at the back of the mouth: at a negative angle its tip
       rises to the ridge behind the upper teeth (l, d, t, n). Before the jaw, so it rides on
       the opening jaw as the lower lip does. -->
  <tongue name="tongue_tip" pivot="0 1.4785 0.125" min-angle="-45" max-angle="5">
    <turn mesh="tongue"/>
  </tongue>

  <!-- The jaw turns about the line through both temporomandibular joints. -->
  <jaw name="jaw" pivot="0 1.530 0.030" min-angle="-2" max-angle="26">
    <turn mesh="skin" region="jaw"/>
    <turn mesh="teeth_lower"/>
    <turn mesh="tongue"/>
    <slide mesh="skin" region="mouth_pocket" offset="0 0 -0.04"/>
    <!-- The upper teeth rest above the lips' hairline gap, so a closed mouth shows none; as the
         mouth opens they come into view below the upper lip. -->
    <slide mesh="teeth_upper" offset="0 -0.0075 0"/>
  </jaw>

  <!-- The upper lids turn about the eyes' centres, sliding over the eyeballs. -->
  <eyelid name="upper_eyelid_left" side="left" mirror="upper_eyelid_right"
          pivot="0.0288 1.554 0.117" min-angle="-8" max-angle="30">
    <turn mesh="skin" region="upper_lid_left"/>
  </eyelid>
</muscle-layout>

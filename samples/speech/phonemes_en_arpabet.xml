<?xml version="1.0" encoding="UTF-8"?>
<!-- The English recogniser's phones (pocketsphinx's en-us model: ARPAbet without stress) → the
     20 visemes of the paper's Table 1, the same classes phonemes_en.xml gives espeak-ng's
     mnemonics for the same sounds. SIL and the model's fillers are the closed, neutral mouth. -->
<phoneme-map version="1" language="en" voice="pocketsphinx en-us">
  <phoneme name="B" viseme="1"/>
  <phoneme name="P" viseme="1"/>
  <phoneme name="M" viseme="1"/>
  <phoneme name="F" viseme="2"/>
  <phoneme name="V" viseme="2"/>
  <phoneme name="D" viseme="3"/>
  <phoneme name="T" viseme="3"/>
  <phoneme name="N" viseme="3"/>
  <phoneme name="L" viseme="4"/>
  <phoneme name="HH" viseme="5"/>
  <phoneme name="K" viseme="5"/>
  <phoneme name="G" viseme="5"/>
  <phoneme name="NG" viseme="5"/>
  <phoneme name="TH" viseme="6"/>
  <phoneme name="DH" viseme="6"/>
  <phoneme name="ZH" viseme="7"/>
  <phoneme name="CH" viseme="7"/>
  <phoneme name="SH" viseme="7"/>
  <phoneme name="R" viseme="7"/>
  <phoneme name="Z" viseme="8"/>
  <phoneme name="S" viseme="8"/>
  <phoneme name="AA" viseme="9"/>
  <phoneme name="EY" viseme="10"/>
  <phoneme name="AO" viseme="11"/>
  <phoneme name="AW" viseme="11"/>
  <phoneme name="OY" viseme="11"/>
  <phoneme name="AY" viseme="11"/>
  <phoneme name="UH" viseme="12"/>
  <phoneme name="OW" viseme="13"/>
  <phoneme name="EH" viseme="14"/>
  <phoneme name="AE" viseme="15"/>
  <phoneme name="AH" viseme="15"/>
  <phoneme name="ER" viseme="16"/>
  <phoneme name="Y" viseme="17"/>
  <phoneme name="IY" viseme="17"/>
  <phoneme name="IH" viseme="17"/>
  <phoneme name="W" viseme="18"/>
  <phoneme name="UW" viseme="18"/>
  <phoneme name="JH" viseme="19"/>
  <phoneme name="SIL" viseme="20"/>
</phoneme-map>

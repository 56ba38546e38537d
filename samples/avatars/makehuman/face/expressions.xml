<?xml version="1.0" encoding="UTF-8"?>
<!-- About 60 named expressions as FACS action-unit intensities (action_units.xml says what
     each AU does to the muscles). An expression with base="x" intensity="k" is x scaled by k.
     The six basic emotions come at three intensities; the paper names pleasure, anger,
     sorrow and joy among its 60. See docs/face-knowledge.md. -->
<expressions version="1">
  <expression name="joy" description="happiness: cheeks raised, lip corners pulled up, lips parted"><au id="6" intensity="0.8"/><au id="12" intensity="1.0"/><au id="25" intensity="0.5"/><au id="26" intensity="0.2"/></expression>
  <expression name="joy_mild" base="joy" intensity="0.4"/>
  <expression name="joy_intense" description="happiness: cheeks raised, lip corners pulled up, lips parted, strongly"><au id="6" intensity="1.0"/><au id="12" intensity="1.0"/><au id="25" intensity="0.65"/><au id="26" intensity="0.5"/></expression>
  <expression name="anger" description="brows down and together, lids tight, lips pressed"><au id="4" intensity="1.0"/><au id="5" intensity="0.3"/><au id="7" intensity="0.8"/><au id="23" intensity="0.8"/><au id="24" intensity="0.6"/></expression>
  <expression name="anger_mild" base="anger" intensity="0.4"/>
  <expression name="anger_intense" description="brows down and together, lids tight, lips pressed, strongly"><au id="4" intensity="1.0"/><au id="5" intensity="0.39"/><au id="7" intensity="1.0"/><au id="9" intensity="0.4"/><au id="10" intensity="0.5"/><au id="23" intensity="1.0"/><au id="24" intensity="0.78"/></expression>
  <expression name="sadness" description="inner brows up, lip corners down"><au id="1" intensity="0.9"/><au id="4" intensity="0.5"/><au id="15" intensity="0.9"/><au id="17" intensity="0.4"/><au id="41" intensity="0.3"/></expression>
  <expression name="sadness_mild" base="sadness" intensity="0.4"/>
  <expression name="sadness_intense" description="inner brows up, lip corners down, strongly"><au id="1" intensity="1.0"/><au id="4" intensity="0.65"/><au id="15" intensity="1.0"/><au id="17" intensity="0.52"/><au id="41" intensity="0.39"/></expression>
  <expression name="surprise" description="brows up, upper lids raised, jaw dropped"><au id="1" intensity="1.0"/><au id="2" intensity="1.0"/><au id="5" intensity="1.0"/><au id="25" intensity="0.8"/><au id="26" intensity="0.9"/></expression>
  <expression name="surprise_mild" base="surprise" intensity="0.4"/>
  <expression name="surprise_intense" description="brows up, upper lids raised, jaw dropped, strongly"><au id="1" intensity="1.0"/><au id="2" intensity="1.0"/><au id="5" intensity="1.0"/><au id="25" intensity="1.0"/><au id="26" intensity="1.0"/><au id="27" intensity="0.5"/></expression>
  <expression name="fear" description="brows up and together, lids raised, lips stretched"><au id="1" intensity="1.0"/><au id="2" intensity="0.6"/><au id="4" intensity="0.6"/><au id="5" intensity="1.0"/><au id="20" intensity="0.9"/><au id="25" intensity="0.6"/><au id="26" intensity="0.4"/></expression>
  <expression name="fear_mild" base="fear" intensity="0.4"/>
  <expression name="fear_intense" description="brows up and together, lids raised, lips stretched, strongly"><au id="1" intensity="1.0"/><au id="2" intensity="0.78"/><au id="4" intensity="0.78"/><au id="5" intensity="1.0"/><au id="20" intensity="1.0"/><au id="25" intensity="0.78"/><au id="26" intensity="0.52"/><au id="27" intensity="0.3"/></expression>
  <expression name="disgust" description="nose wrinkled, upper lip raised"><au id="4" intensity="0.3"/><au id="9" intensity="1.0"/><au id="10" intensity="0.8"/><au id="15" intensity="0.4"/><au id="17" intensity="0.5"/></expression>
  <expression name="disgust_mild" base="disgust" intensity="0.4"/>
  <expression name="disgust_intense" description="nose wrinkled, upper lip raised, strongly"><au id="4" intensity="0.39"/><au id="9" intensity="1.0"/><au id="10" intensity="1.0"/><au id="15" intensity="0.52"/><au id="17" intensity="0.65"/></expression>
  <expression name="sorrow" description="the paper's sorrow: grief held in"><au id="1" intensity="1.0"/><au id="4" intensity="0.6"/><au id="15" intensity="1.0"/><au id="17" intensity="0.6"/><au id="41" intensity="0.4"/></expression>
  <expression name="pleasure" description="the paper's pleasure: a content, relaxed smile"><au id="6" intensity="0.5"/><au id="12" intensity="0.7"/><au id="41" intensity="0.15"/></expression>
  <expression name="happiness" description="joy by another name"><au id="6" intensity="0.7"/><au id="12" intensity="0.9"/><au id="25" intensity="0.3"/></expression>
  <expression name="smile" description="a social smile with closed lips"><au id="6" intensity="0.3"/><au id="12" intensity="0.8"/></expression>
  <expression name="smile_open" description="a smile with the lips parted"><au id="6" intensity="0.5"/><au id="12" intensity="0.9"/><au id="25" intensity="0.8"/><au id="26" intensity="0.2"/></expression>
  <expression name="grin" description="a wide toothy smile"><au id="6" intensity="0.7"/><au id="12" intensity="1.0"/><au id="20" intensity="0.4"/><au id="25" intensity="1.0"/><au id="26" intensity="0.3"/></expression>
  <expression name="laugh" description="mouth open, cheeks up, eyes narrowed"><au id="6" intensity="1.0"/><au id="7" intensity="0.3"/><au id="12" intensity="1.0"/><au id="25" intensity="1.0"/><au id="26" intensity="0.8"/></expression>
  <expression name="delight" description="eyes bright, a broad smile"><au id="1" intensity="0.3"/><au id="2" intensity="0.3"/><au id="6" intensity="0.8"/><au id="12" intensity="1.0"/><au id="25" intensity="0.6"/></expression>
  <expression name="amusement" description="a suppressed laugh"><au id="6" intensity="0.6"/><au id="12" intensity="0.7"/><au id="14" intensity="0.3"/><au id="24" intensity="0.2"/></expression>
  <expression name="bliss" description="eyes half closed, soft smile"><au id="6" intensity="0.3"/><au id="12" intensity="0.6"/><au id="41" intensity="0.6"/></expression>
  <expression name="rage" description="fury"><au id="4" intensity="1.0"/><au id="7" intensity="1.0"/><au id="9" intensity="0.5"/><au id="10" intensity="0.8"/><au id="20" intensity="0.5"/><au id="25" intensity="0.6"/><au id="26" intensity="0.3"/></expression>
  <expression name="annoyance" description="mild irritation"><au id="4" intensity="0.5"/><au id="7" intensity="0.3"/><au id="14" intensity="0.3"/><au id="24" intensity="0.3"/></expression>
  <expression name="frown" description="brows pulled down"><au id="4" intensity="0.9"/><au id="15" intensity="0.3"/></expression>
  <expression name="scowl" description="brows down, lip corners down"><au id="4" intensity="1.0"/><au id="7" intensity="0.5"/><au id="15" intensity="0.6"/><au id="17" intensity="0.4"/></expression>
  <expression name="grief" description="deep sorrow, mouth open"><au id="1" intensity="1.0"/><au id="4" intensity="0.7"/><au id="15" intensity="1.0"/><au id="25" intensity="0.6"/><au id="26" intensity="0.3"/><au id="41" intensity="0.3"/></expression>
  <expression name="cry" description="crying"><au id="1" intensity="1.0"/><au id="4" intensity="0.8"/><au id="6" intensity="0.5"/><au id="15" intensity="0.9"/><au id="17" intensity="0.6"/><au id="25" intensity="0.5"/><au id="43" intensity="0.3"/></expression>
  <expression name="disappointment" description="let down"><au id="1" intensity="0.6"/><au id="15" intensity="0.6"/><au id="17" intensity="0.3"/><au id="41" intensity="0.2"/></expression>
  <expression name="worry" description="inner brows up and together"><au id="1" intensity="0.8"/><au id="4" intensity="0.6"/><au id="20" intensity="0.3"/><au id="24" intensity="0.3"/></expression>
  <expression name="anxiety" description="tense and uneasy"><au id="1" intensity="0.7"/><au id="4" intensity="0.5"/><au id="5" intensity="0.3"/><au id="20" intensity="0.5"/></expression>
  <expression name="shock" description="sudden surprise with fear"><au id="1" intensity="1.0"/><au id="2" intensity="1.0"/><au id="5" intensity="1.0"/><au id="20" intensity="0.4"/><au id="26" intensity="1.0"/><au id="27" intensity="0.4"/></expression>
  <expression name="horror" description="fear and disgust"><au id="1" intensity="1.0"/><au id="4" intensity="0.7"/><au id="5" intensity="1.0"/><au id="9" intensity="0.4"/><au id="20" intensity="1.0"/><au id="26" intensity="0.6"/></expression>
  <expression name="awe" description="wonder"><au id="1" intensity="0.7"/><au id="2" intensity="0.7"/><au id="5" intensity="0.4"/><au id="25" intensity="0.7"/><au id="26" intensity="0.4"/></expression>
  <expression name="interest" description="attentive"><au id="1" intensity="0.3"/><au id="2" intensity="0.3"/><au id="5" intensity="0.3"/></expression>
  <expression name="alert" description="eyes wide open"><au id="2" intensity="0.3"/><au id="5" intensity="0.8"/></expression>
  <expression name="contempt" description="scorn with a tightened lip corner"><au id="4" intensity="0.2"/><au id="12" intensity="0.4"/><au id="14" intensity="0.8"/></expression>
  <expression name="sneer" description="upper lip raised in scorn"><au id="4" intensity="0.3"/><au id="9" intensity="0.3"/><au id="10" intensity="0.8"/></expression>
  <expression name="smirk" description="a knowing half smile"><au id="12" intensity="0.5"/><au id="14" intensity="0.6"/></expression>
  <expression name="doubt" description="brows unsure, lips pressed"><au id="1" intensity="0.4"/><au id="4" intensity="0.5"/><au id="17" intensity="0.5"/><au id="24" intensity="0.4"/></expression>
  <expression name="skepticism" description="not convinced"><au id="2" intensity="0.6"/><au id="4" intensity="0.4"/><au id="14" intensity="0.4"/><au id="17" intensity="0.3"/></expression>
  <expression name="suspicion" description="eyes narrowed"><au id="4" intensity="0.6"/><au id="7" intensity="0.8"/><au id="24" intensity="0.3"/></expression>
  <expression name="confusion" description="puzzled"><au id="1" intensity="0.5"/><au id="4" intensity="0.6"/><au id="25" intensity="0.3"/></expression>
  <expression name="thinking" description="concentrated, looking inward"><au id="4" intensity="0.4"/><au id="17" intensity="0.4"/><au id="24" intensity="0.3"/><au id="41" intensity="0.2"/></expression>
  <expression name="concentration" description="focused"><au id="4" intensity="0.7"/><au id="7" intensity="0.5"/><au id="23" intensity="0.4"/></expression>
  <expression name="determination" description="set jaw, firm brows"><au id="4" intensity="0.6"/><au id="7" intensity="0.4"/><au id="17" intensity="0.6"/><au id="24" intensity="0.6"/></expression>
  <expression name="agreement" description="a warm, accepting look"><au id="1" intensity="0.2"/><au id="6" intensity="0.3"/><au id="12" intensity="0.5"/><au id="17" intensity="0.2"/></expression>
  <expression name="disagreement" description="brows down, lips pressed"><au id="4" intensity="0.5"/><au id="15" intensity="0.4"/><au id="17" intensity="0.5"/><au id="24" intensity="0.4"/></expression>
  <expression name="embarrassment" description="an awkward smile"><au id="12" intensity="0.5"/><au id="14" intensity="0.4"/><au id="24" intensity="0.3"/><au id="41" intensity="0.4"/></expression>
  <expression name="shame" description="downcast"><au id="1" intensity="0.5"/><au id="15" intensity="0.4"/><au id="17" intensity="0.3"/><au id="41" intensity="0.7"/></expression>
  <expression name="pride" description="chin up, small smile"><au id="2" intensity="0.2"/><au id="12" intensity="0.5"/><au id="17" intensity="0.5"/></expression>
  <expression name="relief" description="the tension goes"><au id="1" intensity="0.3"/><au id="12" intensity="0.5"/><au id="25" intensity="0.5"/><au id="41" intensity="0.3"/></expression>
  <expression name="pain" description="wincing"><au id="4" intensity="1.0"/><au id="6" intensity="0.7"/><au id="7" intensity="1.0"/><au id="9" intensity="0.6"/><au id="10" intensity="0.7"/><au id="20" intensity="0.6"/><au id="25" intensity="0.5"/><au id="43" intensity="0.4"/></expression>
  <expression name="tiredness" description="heavy lids"><au id="1" intensity="0.2"/><au id="25" intensity="0.2"/><au id="41" intensity="0.8"/></expression>
  <expression name="sleepy" description="eyes almost closed"><au id="25" intensity="0.2"/><au id="43" intensity="0.75"/></expression>
  <expression name="boredom" description="disengaged"><au id="15" intensity="0.2"/><au id="17" intensity="0.2"/><au id="41" intensity="0.5"/></expression>
  <expression name="yawn" description="a wide yawn"><au id="1" intensity="0.4"/><au id="27" intensity="1.0"/><au id="41" intensity="0.6"/></expression>
  <expression name="pout" description="lips pushed out"><au id="15" intensity="0.3"/><au id="17" intensity="0.7"/><au id="18" intensity="0.6"/></expression>
  <expression name="kiss" description="lips puckered"><au id="18" intensity="1.0"/><au id="23" intensity="0.3"/></expression>
  <expression name="whistle" description="lips rounded and small"><au id="18" intensity="0.9"/><au id="22" intensity="0.3"/><au id="26" intensity="0.1"/></expression>
  <expression name="hope" description="a hopeful look"><au id="1" intensity="0.5"/><au id="2" intensity="0.3"/><au id="12" intensity="0.4"/></expression>
  <expression name="tenderness" description="a gentle smile"><au id="1" intensity="0.3"/><au id="12" intensity="0.5"/><au id="41" intensity="0.2"/></expression>
  <expression name="eagerness" description="keen"><au id="1" intensity="0.3"/><au id="2" intensity="0.4"/><au id="5" intensity="0.5"/><au id="12" intensity="0.5"/><au id="25" intensity="0.4"/></expression>
  <expression name="calm" description="relaxed"><au id="41" intensity="0.15"/></expression>
</expressions>

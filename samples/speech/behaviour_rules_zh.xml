<?xml version="1.0" encoding="UTF-8"?>
<!-- Behaviour recommendation for Mandarin (words in tone-numbered pinyin syllables). -->
<behaviour-rules version="1" language="zh">
  <rule words="ni3 nin2" behaviour="gesture" function="point-addressee"/>
  <rule words="wo3" behaviour="gesture" function="point-self"/>
  <rule words="hao3 huan1 ying2" behaviour="gesture" function="greeting"/>
  <rule words="bu4 bu2 mei2 bie2" behaviour="head" action="shake"/>
  <rule words="shi4 dui4 xing2 en4" behaviour="head" action="nod"/>
  <rule words="zai4 jian4" behaviour="gesture" function="farewell"/>
  <rule emphasis="true" behaviour="gesture" function="emphasis-beat"/>
  <rule emphasis="true" behaviour="expression" name="interest" intensity="0.8"/>
  <rule question="true" behaviour="expression" name="interest" intensity="0.7"/>
</behaviour-rules>

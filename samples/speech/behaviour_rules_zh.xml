<?xml version="1.0" encoding="UTF-8"?>
<!-- Behaviour recommendation for Mandarin. Chinese is matched in the characters the script
     writes, not in syllables: 散步 holds the syllable bu4 but no 不. A word given in characters
     matches wherever the text has it, however the text is cut into words (我不知道, 明天|见),
     unless an excepted word covers the place: 不, 没 and 别 negate, but not in the set phrases
     that praise, thank, excuse or join (不错, 不客气, 没关系, 不过, 别人), nor in questions of the
     form A不A (去不去, 好不好), which ask. Greetings and short answers count at the start of a
     sentence only. Scripts written in pinyin are read syllable by syllable, so for them only
     whole phrases are matched (ni3 hao3). Measured on tests/data/behaviour/zh.tsv
     (docs/script.md). -->
<behaviour-rules version="1" language="zh">
  <rule words="你好 您好 你们好 您们好 大家好 早上好 早安 下午好 晚上好 欢迎 嗨 哈喽" phrases="ni3 hao3|nin2 hao3|huan1 ying2"
        at="start" behaviour="gesture" function="greeting"/>
  <rule words="再见 再見 拜拜 回头见 回頭見 明天见 明天見 下次见 下次見 慢走" phrases="zai4 jian4" behaviour="gesture" function="farewell"/>
  <rule words="你 您" except="你好 您好 你们好 您们好" behaviour="gesture" function="point-addressee"/>
  <rule words="我" behaviour="gesture" function="point-self"/>
  <rule words="不 没 沒 别 別"
        except="不错 不錯 不客气 不客氣 没关系 沒關係 没问题 沒問題 没错 沒錯 不过 不過 不但 不仅 不僅 不管 不久 不少 不断 不斷
                不如 不得不 不好意思 不见不散 不見不散 别人 別人 别的 別的 别处 没事 沒事 不论 不論 不然 不同 不停 不时 不時
                对不起 對不起 了不起 差不多 要不然 去不去 来不来 好不好 是不是 对不对 對不對 要不要 能不能 行不行 会不会 會不會
                有没有 有沒有 可不可以 想不想 对不 對不 是不 好不"
        behaviour="head" action="shake"/>
  <rule words="是的 对的 對的 没错 沒錯 当然 當然 好的 嗯 对啊 對啊" behaviour="head" action="nod"/>
  <rule words="是 对 對 行 好 可以" except="是不是 对不对 對不對 好不好 行不行 可不可以 对不起 對不起 对面 對面 好看 好吃 好听 好聽"
        at="start" behaviour="head" action="nod"/>
  <rule emphasis="true" behaviour="gesture" function="emphasis-beat"/>
  <rule emphasis="true" behaviour="expression" name="interest" intensity="0.8"/>
  <rule question="true" behaviour="expression" name="interest" intensity="0.7"/>
</behaviour-rules>

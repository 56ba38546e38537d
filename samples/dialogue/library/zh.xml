<?xml version="1.0" encoding="UTF-8"?>
<!-- 河滨市图书馆的咨询台：the same desk as en.xml, in Mandarin, Chinese characters in and out.
     A plain term's characters must stand together (开门); terms may have other words between
     them. Numbers in answers are written in characters, as they are read aloud. -->
<recipes version="1" lang="zh" name="河滨市图书馆">
  <stopwords>
    的 了 吗 呢 吧 啊 呀 嗯 哦 我 你 您 他 她 们 是 在 有 请 问 想 要 可 以 能 会 这 那 个 些 一 下 就 都 也 还 和 跟 给 把 被 对
  </stopwords>

  <synonyms id="open">开门, 关门, 营业, 开放, 开馆, 闭馆, 几点, 时间, 上班, 下班</synonyms>
  <synonyms id="hello">你好, 您好, 早上好, 下午好, 晚上好, 哈喽, 嗨</synonyms>
  <synonyms id="bye">再见, 拜拜, 回见, 没有了, 没事了, 就这些, 走了</synonyms>
  <synonyms id="thanks">谢谢, 多谢, 感谢, 谢了</synonyms>
  <synonyms id="book">书, 图书, 书籍, 资料, 光盘, 借的东西</synonyms>
  <synonyms id="renew">续借, 续期, 延期, 延长, 多借几天</synonyms>
  <synonyms id="card">借书证, 读者证, 图书证, 卡, 证</synonyms>
  <synonyms id="where">哪里, 哪儿, 在哪, 怎么走, 位置, 找</synonyms>
  <synonyms id="borrow">借, 借书, 借阅</synonyms>
  <synonyms id="late">罚款, 逾期, 超期, 过期, 滞纳金, 晚还</synonyms>
  <synonyms id="computer">电脑, 计算机, 上网机</synonyms>
  <synonyms id="print">打印, 复印, 扫描, 打印机</synonyms>
  <synonyms id="room">研讨室, 自习室, 会议室, 房间, 学习室</synonyms>
  <synonyms id="event">活动, 讲座, 课程, 故事会, 展览</synonyms>
  <synonyms id="child">孩子, 儿童, 小朋友, 小孩, 宝宝, 少儿</synonyms>
  <synonyms id="toilet">厕所, 洗手间, 卫生间</synonyms>
  <synonyms id="eat">咖啡, 吃, 喝, 饮料, 餐厅, 食物</synonyms>
  <synonyms id="wheelchair">轮椅, 电梯, 无障碍, 残疾, 坡道</synonyms>
  <synonyms id="ebook">电子书, 有声书, 数字, 手机, 应用, 网上</synonyms>
  <synonyms id="phone">电话, 联系, 邮箱, 邮件</synonyms>
  <synonyms id="person">人工, 真人, 工作人员, 馆员, 图书管理员</synonyms>
  <synonyms id="yes">是的, 对, 对的, 有, 好的, 好, 嗯嗯, 没错, 当然</synonyms>
  <synonyms id="no">不, 没有, 没带, 不是, 不对, 没</synonyms>

  <slot id="day">
    <value id="monday" say="星期一">星期一, 周一, 礼拜一</value>
    <value id="tuesday" say="星期二">星期二, 周二, 礼拜二</value>
    <value id="wednesday" say="星期三">星期三, 周三, 礼拜三</value>
    <value id="thursday" say="星期四">星期四, 周四, 礼拜四</value>
    <value id="friday" say="星期五">星期五, 周五, 礼拜五</value>
    <value id="saturday" say="星期六">星期六, 周六, 礼拜六</value>
    <value id="sunday" say="星期天">星期天, 星期日, 周日, 礼拜天, 礼拜日</value>
    <value id="weekend" say="周末">周末</value>
    <value id="today" say="今天">今天, 今晚, 现在</value>
    <value id="tomorrow" say="明天">明天</value>
  </slot>
  <slot id="section">
    <value id="fiction" say="小说">小说, 文学</value>
    <value id="children" say="少儿图书馆">少儿图书, 儿童图书, 绘本, 童书</value>
    <value id="reference" say="参考书">参考书, 工具书, 词典, 百科</value>
    <value id="newspapers" say="报刊">报纸, 杂志, 报刊, 期刊</value>
    <value id="music" say="音乐和电影">音乐, 电影, 影片</value>
    <value id="history" say="地方史">地方史, 历史, 档案, 家谱</value>
    <value id="languages" say="外文图书">外文, 英文书, 外语</value>
  </slot>
  <slot id="card-number" type="number" digits="6-14" say="digits"/>

  <moment id="arrive">
    <answer><sentence><gesture function="greeting"/>您好，<expression name="smile" intensity="0.6">欢迎</expression>来到河滨市图书馆。</sentence>
      <sentence>我可以帮您查开放时间、办借书证、续借图书，还可以告诉您东西在哪儿。请问有什么可以帮您？</sentence></answer>
  </moment>
  <moment id="leave">
    <answer><sentence><gesture function="farewell"/>再见，<expression name="smile" intensity="0.5">祝您阅读愉快</expression>。</sentence></answer>
  </moment>
  <moment id="fallback">
    <answer><sentence><expression name="confusion" intensity="0.5">不好意思</expression>，我没太听明白。</sentence>
      <sentence>您能换个说法吗？比如：星期天几点开门？</sentence></answer>
    <answer><sentence><gesture function="uncertainty-shrug"/>抱歉，我不太确定您的意思。</sentence>
      <sentence>我知道开放时间、借书证、续借、罚款、电脑、房间和活动。您问的是哪一个？</sentence></answer>
  </moment>
  <moment id="clarify">
    <answer><sentence><expression name="interest" intensity="0.5">您是想问</expression>{title}吗？</sentence></answer>
  </moment>
  <moment id="abandon">
    <answer><sentence>那我们先不说这个了。<head action="nod"/>还有别的可以帮您吗？</sentence></answer>
  </moment>

  <intent id="greeting" title="打招呼">
    <pattern>~hello</pattern>
    <answer><sentence><gesture function="greeting"/>您好！<expression name="smile" intensity="0.5">今天有什么可以帮您？</expression></sentence></answer>
    <answer><sentence><expression name="smile" intensity="0.5">你好</expression>。您想了解什么？</sentence></answer>
  </intent>

  <intent id="hours" title="开放时间" topic="hours">
    <pattern>~open</pattern>
    <pattern>{day} ~open</pattern>
    <pattern>开 到 几点</pattern>
    <answer if="day=sunday">星期天我们中午十二点开门，下午五点关门。</answer>
    <answer if="day=saturday">星期六我们上午十点开门，下午六点关门。</answer>
    <answer if="day=weekend">周末的时候，星期六十点到六点开放，星期天中午十二点到五点开放。</answer>
    <answer if="day=today">今天我们开到晚上八点。<head action="nod"/>您还来得及。</answer>
    <answer if="day">{day}我们从早上九点开到晚上八点。</answer>
    <answer><sentence><gesture function="enumeration"/>星期一到星期五，我们从早上九点开到晚上八点。</sentence>
      <sentence>星期六十点到六点，星期天中午十二点到五点。</sentence></answer>
  </intent>

  <intent id="holidays" title="节假日开放" topic="hours">
    <pattern>(节假日|假期|过年|春节|国庆|元旦|放假|节日)</pattern>
    <answer>法定节假日我们闭馆，除夕下午四点关门。还书箱一直开着。</answer>
  </intent>

  <intent id="location" title="图书馆在哪儿">
    <pattern>图书馆 ~where</pattern>
    <pattern>(地址|地点|怎么去|怎么过去)</pattern>
    <pattern>你们 在 ~where</pattern>
    <answer><sentence><gesture function="point-addressee"/>我们在河滨街十二号，就在市政厅对面。</sentence>
      <sentence>入口在街角，蓝色大钟的下面。</sentence></answer>
  </intent>

  <intent id="transport" title="坐车来图书馆">
    <pattern>(公交|公车|巴士|地铁|火车|坐车|几路)</pattern>
    <answer>四路和十九路公交车在门口的市政厅站停。火车站沿着河滨街走十分钟就到。</answer>
  </intent>

  <intent id="parking" title="停车">
    <pattern>(停车|车位|开车|自行车|单车)</pattern>
    <answer>我们没有自己的停车场，不过马路对面有市政厅停车场，第一个小时免费。自行车架就在入口旁边。</answer>
  </intent>

  <intent id="join" title="办借书证">
    <pattern>办 ~card</pattern>
    <pattern>(注册|办理|申请|入会|成为读者)</pattern>
    <pattern>怎么 (办|拿到) ~card</pattern>
    <answer><sentence><gesture function="offer"/>办证是<emphasis>免费</emphasis>的。</sentence>
      <sentence>请带上身份证和一份有您地址的信件或者账单，到前台办理，五分钟就好。</sentence></answer>
  </intent>

  <intent id="lost-card" title="借书证丢了">
    <pattern>~card (丢|掉|不见|找不到|坏)</pattern>
    <pattern>(丢|掉|忘带|补办) ~card</pattern>
    <pattern>补办</pattern>
    <answer><sentence><expression name="worry" intensity="0.4">真遗憾。</expression></sentence>
      <sentence>请带身份证到前台，我们会把旧卡挂失，再给您一张新卡。第一次补办是免费的。</sentence></answer>
  </intent>

  <intent id="renew" title="续借图书" recipe="renew">
    <pattern>~renew</pattern>
    <pattern>~book 多 借</pattern>
  </intent>

  <intent id="borrow" title="能借几本、借多久">
    <pattern>借 几本</pattern>
    <pattern>借 多久</pattern>
    <pattern>能 借 多少</pattern>
    <pattern>~borrow</pattern>
    <answer><sentence><gesture function="enumeration"/>一张证最多可以同时借二十件。</sentence>
      <sentence>图书借期三个星期，影片一个星期，都可以续借两次。</sentence></answer>
  </intent>

  <intent id="return" title="还书">
    <pattern>(还书|归还|还回|还书箱|还 ~book)</pattern>
    <answer><sentence><gesture function="point-addressee"/>您可以在门口的自助机还书，闭馆的时候也可以投进外面的还书箱。</sentence></answer>
  </intent>

  <intent id="fines" title="逾期罚款">
    <pattern>~late</pattern>
    <answer><sentence>成人每件逾期一天罚两毛钱，每件最多五块钱。</sentence>
      <sentence><expression name="smile" intensity="0.4">少儿图书不罚款。</expression>可以在前台或者网上交。</sentence></answer>
  </intent>

  <intent id="reserve" title="预约图书">
    <pattern>(预约|预订|预留|借不到|被借走)</pattern>
    <answer><sentence><gesture function="offer"/>馆里的书都可以在网上或者前台预约。</sentence>
      <sentence>预约是免费的，书到了我们会发邮件通知您到预约架去取。</sentence></answer>
  </intent>

  <intent id="find-section" title="找某个区域">
    <pattern>{section} ~where</pattern>
    <pattern>{section}</pattern>
    <answer if="section=children"><sentence><gesture function="point-addressee"/>少儿图书馆在一楼，往里走左手边，绘本后面。</sentence></answer>
    <answer if="section=fiction">小说在二楼，按作者的姓排列。楼梯和电梯都在前台后面。</answer>
    <answer if="section=reference">参考书在三楼安静的阅览室里。</answer>
    <answer if="section=newspapers">报纸和杂志在一楼窗边的阅读角。</answer>
    <answer if="section=music">音乐和电影在一楼入口的右边。</answer>
    <answer if="section=history">地方史阅览室在三楼，工作日上午十点到下午四点开放。</answer>
    <answer if="section=languages">外文图书，包括英文书，在二楼靠窗的地方。</answer>
    <answer>请告诉我您找哪个区域，我来告诉您在哪儿。</answer>
  </intent>

  <intent id="find-book" title="找一本书">
    <pattern>~book 在 ~where</pattern>
    <pattern>(找|查|有没有) ~book</pattern>
    <pattern>(目录|检索|书目)</pattern>
    <answer><sentence>您可以在馆里任何一台电脑上，或者在我们的网站上查目录。</sentence>
      <sentence>索书号告诉您书在哪个书架。也可以直接问前台，<expression name="smile" intensity="0.4">我们很喜欢帮人找书</expression>。</sentence></answer>
  </intent>

  <intent id="wifi" title="无线网络">
    <pattern>(无线|网络|上网|密码|wifi|wi fi)</pattern>
    <answer>无线网络叫河滨图书馆，不用密码。打开页面以后点同意就可以了。</answer>
  </intent>

  <intent id="computers" title="使用电脑">
    <pattern>~computer</pattern>
    <answer><sentence>公用电脑在二楼。</sentence>
      <sentence>凭借书证每天可以免费用两个小时，可以在前台或者网上预约。</sentence></answer>
  </intent>

  <intent id="printing" title="打印和复印">
    <pattern>~print</pattern>
    <answer>黑白打印和复印每页一毛钱，彩色五毛钱。打印机在电脑旁边。</answer>
  </intent>

  <intent id="rooms" title="预约研讨室">
    <pattern>~room</pattern>
    <pattern>(安静|学习|开会)</pattern>
    <answer><sentence>我们有四间研讨室，每间最多六个人，持证读者免费使用。</sentence>
      <sentence>可以在前台或者网上预约，每次最多三个小时。想安静学习的话，三楼的阅览室一直开放。</sentence></answer>
  </intent>

  <intent id="events" title="活动和讲座">
    <pattern>~event</pattern>
    <pattern>(最近|这周) 有 什么</pattern>
    <answer><sentence><expression name="joy" intensity="0.5">我们经常有活动。</expression></sentence>
      <sentence>每周二和周四上午有给小朋友的故事会，周三下午有电脑辅导，每个月第一个星期五有作家讲座。</sentence></answer>
  </intent>

  <intent id="children" title="给孩子的服务">
    <pattern>~child</pattern>
    <answer><sentence><expression name="smile" intensity="0.5">非常欢迎小朋友。</expression></sentence>
      <sentence>孩子从出生就可以办自己的证，不罚款。少儿图书馆在一楼，每周有两次故事会。</sentence></answer>
  </intent>

  <intent id="accessibility" title="无障碍设施">
    <pattern>~wheelchair</pattern>
    <pattern>(台阶|楼梯|婴儿车|推车)</pattern>
    <answer>整栋楼都是无障碍的。入口有坡道和自动门，前台后面的电梯每层都到。</answer>
  </intent>

  <intent id="toilets" title="洗手间">
    <pattern>~toilet</pattern>
    <answer><sentence><gesture function="point-addressee"/>洗手间在一楼电梯后面，那里也有无障碍洗手间和母婴室。</sentence></answer>
  </intent>

  <intent id="food" title="吃的喝的">
    <pattern>~eat</pattern>
    <answer>一楼有一个小咖啡馆，开到下午五点。带盖子的饮料哪里都可以喝，吃东西请在咖啡馆里。</answer>
  </intent>

  <intent id="ebooks" title="电子书和图书馆应用">
    <pattern>~ebook</pattern>
    <answer><sentence><gesture function="offer"/>有借书证就可以通过我们的应用免费借电子书和有声书。</sentence>
      <sentence>用证号和密码登录，一次可以借十本。</sentence></answer>
  </intent>

  <intent id="donate" title="捐书">
    <pattern>(捐|捐赠|捐书|送给)</pattern>
    <answer>谢谢您想着我们！近十年出版、品相好的书可以送到前台。杂志和教科书我们不收。</answer>
  </intent>

  <intent id="volunteer" title="志愿者和工作">
    <pattern>(志愿者|义工|工作|招聘|兼职)</pattern>
    <answer>非常欢迎您来帮忙。志愿者陪孩子读书，也帮人用电脑。可以到前台拿一张表，正式工作请看市政府的招聘网页。</answer>
  </intent>

  <intent id="contact" title="联系图书馆">
    <pattern>~phone</pattern>
    <answer>您可以打电话五五五二一三四，或者发邮件。开放时间都有人接电话。</answer>
  </intent>

  <intent id="human" title="找工作人员">
    <pattern>~person</pattern>
    <pattern>找 (人|人工)</pattern>
    <answer><sentence><head action="nod"/>当然可以。前台的馆员很乐意帮您，开放时间也可以打电话。</sentence></answer>
  </intent>

  <intent id="about" title="我是谁" follow-up="no">
    <pattern>你 是 谁</pattern>
    <pattern>(机器人|程序|真人吗|名字)</pattern>
    <answer><sentence><gesture function="point-self"/>我是图书馆的虚拟助手，一个电脑程序。</sentence>
      <sentence><expression name="smile" intensity="0.4">我能回答关于图书馆的问题</expression>，其他的事情前台的工作人员可以帮您。</sentence></answer>
  </intent>

  <intent id="help" title="我能帮什么" follow-up="no">
    <pattern>(帮忙|帮助|能 做 什么|会 什么|功能)</pattern>
    <answer><sentence><gesture function="enumeration"/>我可以告诉您开放时间、怎么办证和续借、罚款、电脑、打印、房间和活动，还有东西在哪儿。</sentence>
      <sentence>您想了解什么？</sentence></answer>
  </intent>

  <intent id="thanks" title="道谢" follow-up="no">
    <pattern>~thanks</pattern>
    <answer><sentence><expression name="smile" intensity="0.6">不客气。</expression>还有别的吗？</sentence></answer>
    <answer><sentence><head action="nod"/><expression name="smile" intensity="0.5">很高兴帮到您。</expression>还需要什么吗？</sentence></answer>
  </intent>

  <intent id="bye" title="告别" closes="yes" follow-up="no">
    <pattern>~bye</pattern>
    <answer><sentence><gesture function="farewell"/>再见！<expression name="smile" intensity="0.5">欢迎再来。</expression></sentence></answer>
  </intent>

  <intent id="yes" title="是" follow-up="no">
    <pattern>~yes</pattern>
    <answer><sentence><head action="nod"/>好的。您还想了解什么？</sentence></answer>
  </intent>

  <intent id="no" title="不是" follow-up="no">
    <pattern>~no</pattern>
    <answer><sentence>好的。<head action="nod"/>还有别的可以帮您吗？</sentence></answer>
  </intent>

  <recipe id="renew">
    <step id="ask-card">
      <say><sentence><head action="nod"/>我可以帮您把借的东西再续借三个星期。</sentence>
        <sentence>您带借书证了吗？</sentence></say>
      <on slot="card-number" next="done"/>
      <on intent="no" next="no-card"/>
      <on intent="yes" next="ask-number"/>
      <retry>您带借书证了吗？带了还是没带？</retry>
    </step>
    <step id="ask-number">
      <say>请把证背面条形码下面的号码念给我。</say>
      <on slot="card-number" next="done"/>
      <retry>证号有六到十四位数字，请一位一位地念给我。</retry>
      <retry>我还是没听到号码，您可以直接输入吗？</retry>
    </step>
    <step id="no-card">
      <say>没关系。您可以到前台用姓名和出生日期查到您的账户，或者以后用证号在网上续借。</say>
    </step>
    <step id="done">
      <say><sentence><expression name="smile" intensity="0.5">谢谢。</expression>证号{card-number}上的所有图书都续借了三个星期。</sentence>
        <sentence>还有别的吗？</sentence></say>
    </step>
  </recipe>
</recipes>

<?xml version="1.0" encoding="UTF-8"?>
<!-- The help desk of a city library, in English: what the live-help avatar understands and
     answers (docs/dialogue.md). Patterns: words in order, (a|b) one of, [x] optional, ~set a
     synonym set, {slot} a slot. Answers are script markup (docs/script.md). -->
<recipes version="1" lang="en" name="Riverside City Library">
  <stopwords>
    a an the i me my we our you your is are am be do does did can could would will shall should
    to of in on at for with about please just there it this that and or so some any how what
    want wanna like need know tell get have has had if hi hey ok okay um uh well then also actually sorry excuse oh
  </stopwords>

  <synonyms id="open">open, opening, opening hours, opening times, hours, close, closing, closing time, closed, shut</synonyms>
  <synonyms id="hello">hello, hi there, hey there, good morning, good afternoon, good evening, greetings, howdy</synonyms>
  <synonyms id="bye">bye, goodbye, good bye, see you, farewell, that is all, that all, nothing else, i am done, bye bye</synonyms>
  <synonyms id="thanks">thanks, thank you, thank, cheers, much appreciated, great help</synonyms>
  <synonyms id="book">book, books, item, items, loan, loans, novel, dvd, dvds, things i borrowed</synonyms>
  <synonyms id="renew">renew, renewal, extend, extension, keep longer, more time</synonyms>
  <synonyms id="card">card, library card, membership, member, account</synonyms>
  <synonyms id="where">where, location, find, way to</synonyms>
  <synonyms id="borrow">borrow, check out, take out, take home, lend</synonyms>
  <synonyms id="late">late, overdue, fine, fines, fee, fees, penalty, charge</synonyms>
  <synonyms id="computer">computer, computers, pc, laptop, terminal</synonyms>
  <synonyms id="print">print, printing, printer, copy, copier, photocopy, scan, scanner</synonyms>
  <synonyms id="room">room, study room, meeting room, group room, space</synonyms>
  <synonyms id="event">event, events, activity, activities, program, programme, workshop, class, talk, story time</synonyms>
  <synonyms id="child">child, children, kid, kids, baby, toddler, teen, teenager, family</synonyms>
  <synonyms id="toilet">toilet, toilets, restroom, bathroom, washroom, loo, ladies, gents</synonyms>
  <synonyms id="eat">cafe, coffee, food, eat, drink, snack, lunch</synonyms>
  <synonyms id="wheelchair">wheelchair, lift, elevator, accessible, accessibility, step free, disabled, ramp</synonyms>
  <synonyms id="ebook">ebook, ebooks, e book, audiobook, audiobooks, app, digital, online library, kindle</synonyms>
  <synonyms id="phone">phone, telephone, call, number to call, email, e mail, contact</synonyms>
  <synonyms id="person">person, human, librarian, staff, somebody real, someone real, real person</synonyms>
  <synonyms id="yes">yes, yeah, yep, sure, right, correct, i do, i have, of course, exactly, that is right, please do</synonyms>
  <synonyms id="no">no, nope, not really, i do not, i have not, i dont, i havent, not that, wrong</synonyms>

  <slot id="day">
    <value id="monday" say="Monday">monday, mon</value>
    <value id="tuesday" say="Tuesday">tuesday, tue, tues</value>
    <value id="wednesday" say="Wednesday">wednesday, wed</value>
    <value id="thursday" say="Thursday">thursday, thu, thurs</value>
    <value id="friday" say="Friday">friday, fri</value>
    <value id="saturday" say="Saturday">saturday, sat</value>
    <value id="sunday" say="Sunday">sunday, sun</value>
    <value id="weekend" say="the weekend">weekend, weekends</value>
    <value id="today" say="today">today, tonight, now</value>
    <value id="tomorrow" say="tomorrow">tomorrow</value>
  </slot>
  <slot id="section">
    <value id="fiction" say="fiction">fiction, novels, stories</value>
    <value id="children" say="the children's library">children's books, children's library, kids books, picture books</value>
    <value id="reference" say="reference">reference, encyclopedia, dictionaries</value>
    <value id="newspapers" say="newspapers and magazines">newspaper, newspapers, magazine, magazines, papers</value>
    <value id="music" say="music and films">music, cds, films, movies</value>
    <value id="history" say="local history">local history, history, archive, archives, family history</value>
    <value id="languages" say="languages">languages, language, foreign language, chinese books</value>
  </slot>
  <slot id="card-number" type="number" digits="6-14" say="digits"/>

  <moment id="arrive">
    <answer><sentence><gesture function="greeting"/>Hello, and <expression name="smile" intensity="0.6">welcome</expression> to Riverside City Library.</sentence>
      <sentence>I can help with opening hours, library cards, renewals and finding your way. What can I do for you?</sentence></answer>
  </moment>
  <moment id="leave">
    <answer><sentence><gesture function="farewell"/>Goodbye, and <expression name="smile" intensity="0.5">enjoy your reading</expression>.</sentence></answer>
  </moment>
  <moment id="fallback">
    <answer><sentence><expression name="confusion" intensity="0.5">I'm sorry</expression>, I didn't quite get that.</sentence>
      <sentence>Could you ask it another way? For example: when are you open on Sunday?</sentence></answer>
    <answer><sentence><gesture function="uncertainty-shrug"/>I'm not sure I understood.</sentence>
      <sentence>I know about opening hours, cards, renewals, fines, computers, rooms and events. Which one is it?</sentence></answer>
  </moment>
  <moment id="clarify">
    <answer><sentence><expression name="interest" intensity="0.5">Did you mean</expression> {title}?</sentence></answer>
  </moment>
  <moment id="abandon">
    <answer><sentence>Let's leave that for now. <head action="nod"/>Is there anything else I can help with?</sentence></answer>
  </moment>

  <intent id="greeting" title="a greeting">
    <pattern>~hello</pattern>
    <pattern>hi</pattern>
    <pattern>hey</pattern>
    <answer><sentence><gesture function="greeting"/>Hello! <expression name="smile" intensity="0.5">How can I help you today?</expression></sentence></answer>
    <answer><sentence><expression name="smile" intensity="0.5">Hi there</expression>. What would you like to know?</sentence></answer>
  </intent>

  <intent id="hours" title="our opening hours" topic="hours">
    <pattern>when ~open</pattern>
    <pattern>what time ~open</pattern>
    <pattern>~open {day}</pattern>
    <pattern>~open</pattern>
    <pattern>[are] you open</pattern>
    <answer if="day=sunday">On Sunday we are open from noon until five in the afternoon.</answer>
    <answer if="day=saturday">On Saturday we open at ten in the morning and close at six.</answer>
    <answer if="day=weekend">At the weekend we open from ten to six on Saturday, and from noon to five on Sunday.</answer>
    <answer if="day=today">Today we are open until eight in the evening. <head action="nod"/>You still have time.</answer>
    <answer if="day">On {day} we are open from nine in the morning until eight in the evening.</answer>
    <answer><sentence><gesture function="enumeration"/>From Monday to Friday we are open from nine in the morning until eight in the evening.</sentence>
      <sentence>On Saturday from ten to six, and on Sunday from noon to five.</sentence></answer>
  </intent>

  <intent id="holidays" title="opening on public holidays" topic="hours">
    <pattern>(holiday|holidays|christmas|new year|easter|bank holiday|public holiday)</pattern>
    <answer>We are closed on public holidays, and we close at four on Christmas Eve and New Year's Eve. The book drop stays open.</answer>
  </intent>

  <intent id="location" title="where the library is">
    <pattern>~where [is] [the] library</pattern>
    <pattern>(address|located|location)</pattern>
    <pattern>how [do] [i] get there</pattern>
    <pattern>where are you</pattern>
    <answer><sentence><gesture function="point-addressee"/>We are at twelve River Street, opposite the town hall.</sentence>
      <sentence>The entrance is on the corner, under the blue clock.</sentence></answer>
  </intent>

  <intent id="transport" title="buses and trains to the library">
    <pattern>(bus|buses|train|tram|metro|underground|public transport)</pattern>
    <answer>Buses four and nineteen stop right outside, at Town Hall. The train station is a ten minute walk down River Street.</answer>
  </intent>

  <intent id="parking" title="parking">
    <pattern>(park|parking|car park|car|bike|bicycle)</pattern>
    <answer>There is no car park of our own, but the town hall car park is across the road, free for the first hour. Bike racks are beside the entrance.</answer>
  </intent>

  <intent id="join" title="getting a library card">
    <pattern>(join|sign up|register|registration|become member|new card|get ~card|apply)</pattern>
    <pattern>how [do] [i] get [a] ~card</pattern>
    <answer><sentence><gesture function="offer"/>Joining is <emphasis>free</emphasis>.</sentence>
      <sentence>Bring a photo ID and something with your address on it, such as a letter or a bill, to the front desk. Your card is ready in five minutes.</sentence></answer>
  </intent>

  <intent id="lost-card" title="a lost library card">
    <pattern>(lost|lose|stolen|missing|forgot|broken|damaged) ~card</pattern>
    <pattern>~card (lost|stolen|missing)</pattern>
    <answer><sentence><expression name="worry" intensity="0.4">Sorry to hear that.</expression></sentence>
      <sentence>Come to the front desk with a photo ID and we will block the old card and give you a new one. The first replacement is free.</sentence></answer>
  </intent>

  <intent id="renew" title="renewing your loans" recipe="renew">
    <pattern>~renew</pattern>
    <pattern>~renew ~book</pattern>
    <pattern>~book longer</pattern>
  </intent>

  <intent id="borrow" title="how many books you can borrow, and for how long">
    <pattern>how many ~book</pattern>
    <pattern>how long ~borrow</pattern>
    <pattern>~borrow</pattern>
    <pattern>loan period</pattern>
    <answer><sentence><gesture function="enumeration"/>With one card you can borrow up to twenty items at a time.</sentence>
      <sentence>Books are lent for three weeks, films for one week, and you can renew them twice.</sentence></answer>
  </intent>

  <intent id="return" title="returning books">
    <pattern>(return|returning|bring back|give back|drop off|book drop)</pattern>
    <answer><sentence><gesture function="point-addressee"/>You can return items at the self-service machine by the door, or any time in the book drop outside, even when we are closed.</sentence></answer>
  </intent>

  <intent id="fines" title="late fees">
    <pattern>~late</pattern>
    <pattern>~book ~late</pattern>
    <pattern>pay ~late</pattern>
    <answer><sentence>Adults pay twenty cents a day for each late item, up to five dollars an item.</sentence>
      <sentence><expression name="smile" intensity="0.4">Children's books have no fines at all.</expression> You can pay at the desk or online.</sentence></answer>
  </intent>

  <intent id="reserve" title="reserving a book">
    <pattern>(reserve|reservation|hold|on hold|request|order)</pattern>
    <pattern>~book [is] (out|taken|not there|unavailable)</pattern>
    <answer><sentence><gesture function="offer"/>You can reserve any book in our catalogue, online or here at the desk.</sentence>
      <sentence>It costs nothing, and we send you an email when it is waiting for you on the holds shelf.</sentence></answer>
  </intent>

  <intent id="find-section" title="finding a section of the library">
    <pattern>~where {section}</pattern>
    <pattern>{section}</pattern>
    <answer if="section=children"><sentence><gesture function="point-addressee"/>The children's library is on the ground floor, at the back on the left, past the picture books.</sentence></answer>
    <answer if="section=fiction">Fiction is on the first floor, sorted by the author's surname. The stairs and the lift are behind the front desk.</answer>
    <answer if="section=reference">Reference is on the second floor, in the quiet reading room.</answer>
    <answer if="section=newspapers">Newspapers and magazines are in the reading corner on the ground floor, beside the windows.</answer>
    <answer if="section=music">Music and films are on the ground floor, to the right of the entrance.</answer>
    <answer if="section=history">The local history room is on the second floor. It is open from ten to four on weekdays.</answer>
    <answer if="section=languages">Books in other languages, Chinese among them, are on the first floor by the windows.</answer>
    <answer>Let me know which section you are looking for, and I will tell you where it is.</answer>
  </intent>

  <intent id="find-book" title="finding a particular book">
    <pattern>~where [a] ~book</pattern>
    <pattern>(looking for|search|catalogue|catalog|have you got|do you have) [a] ~book</pattern>
    <pattern>(catalogue|catalog)</pattern>
    <answer><sentence>You can search our catalogue on any computer here, or on our website.</sentence>
      <sentence>The shelf mark tells you where it stands. Or just ask at the desk, <expression name="smile" intensity="0.4">we love finding books</expression>.</sentence></answer>
  </intent>

  <intent id="wifi" title="the wireless internet">
    <pattern>(wifi|wi fi|wireless|internet|password|network)</pattern>
    <answer>The wireless network is called Riverside Library, and it needs no password. Just accept the terms when the page opens.</answer>
  </intent>

  <intent id="computers" title="using the computers">
    <pattern>~computer</pattern>
    <pattern>use [a] ~computer</pattern>
    <answer><sentence>The public computers are on the first floor.</sentence>
      <sentence>With your library card you get two hours a day for free. You can book one at the desk or online.</sentence></answer>
  </intent>

  <intent id="printing" title="printing and copying">
    <pattern>~print</pattern>
    <answer>Printing and copying cost ten cents a page in black and white, and fifty cents in colour. The printer is next to the computers.</answer>
  </intent>

  <intent id="rooms" title="booking a study room">
    <pattern>(book|reserve|rent|hire) [a] ~room</pattern>
    <pattern>~room</pattern>
    <pattern>(quiet|study|studying|meeting)</pattern>
    <answer><sentence>We have four study rooms for up to six people, free for card holders.</sentence>
      <sentence>Book them for up to three hours at the desk or online. For silent study, the reading room on the second floor is always open.</sentence></answer>
  </intent>

  <intent id="events" title="events and workshops">
    <pattern>~event</pattern>
    <pattern>what is on</pattern>
    <pattern>(happening|going on)</pattern>
    <answer><sentence><expression name="joy" intensity="0.5">There is always something on.</expression></sentence>
      <sentence>Story time for little ones is on Tuesday and Thursday mornings, there is a computer help session on Wednesday afternoons, and an author talk on the first Friday of the month.</sentence></answer>
  </intent>

  <intent id="children" title="what we have for children">
    <pattern>~child</pattern>
    <answer if="section=children"><sentence><gesture function="point-addressee"/>The children's library is on the ground floor, at the back on the left.</sentence></answer>
    <answer><sentence><expression name="smile" intensity="0.5">Children are very welcome.</expression></sentence>
      <sentence>They can have their own card from birth, with no fines, and the children's library is on the ground floor with story time twice a week.</sentence></answer>
  </intent>

  <intent id="accessibility" title="access for wheelchairs">
    <pattern>~wheelchair</pattern>
    <pattern>(stairs|steps|pushchair|stroller|pram)</pattern>
    <answer>The whole building is step free. The entrance has a ramp and an automatic door, and the lift behind the front desk goes to every floor.</answer>
  </intent>

  <intent id="toilets" title="the toilets">
    <pattern>~toilet</pattern>
    <answer><sentence><gesture function="point-addressee"/>The toilets are on the ground floor, behind the lift. There is an accessible toilet and a baby changing room there too.</sentence></answer>
  </intent>

  <intent id="food" title="food and drink">
    <pattern>~eat</pattern>
    <answer>There is a small cafe on the ground floor, open until five. Drinks with a lid are fine everywhere, but please keep food in the cafe.</answer>
  </intent>

  <intent id="ebooks" title="e-books and the library app">
    <pattern>~ebook</pattern>
    <pattern>read online</pattern>
    <answer><sentence><gesture function="offer"/>With your card you can borrow e-books and audiobooks for free, through our library app.</sentence>
      <sentence>Sign in with your card number and your PIN. You can have ten titles at a time.</sentence></answer>
  </intent>

  <intent id="donate" title="donating books">
    <pattern>(donate|donation|donating|give away|give you) [my] [old] [~book]</pattern>
    <answer>Thank you for thinking of us! We take books in good condition from the last ten years, at the front desk. We cannot take magazines or textbooks.</answer>
  </intent>

  <intent id="volunteer" title="volunteering and jobs">
    <pattern>(volunteer|volunteering|job|jobs|work here|working here|vacancy|vacancies)</pattern>
    <answer>We would love your help. Volunteers read with children and help people with computers. Ask at the desk for a form, or look at the city's jobs page for paid work.</answer>
  </intent>

  <intent id="contact" title="how to contact the library">
    <pattern>~phone</pattern>
    <pattern>(reach|get in touch)</pattern>
    <answer>You can call us on five five five, two one three four, or write to hello at riverside library dot org. The phone is answered during opening hours.</answer>
  </intent>

  <intent id="human" title="talking to a librarian">
    <pattern>(talk|speak) [to] [a] ~person</pattern>
    <pattern>~person</pattern>
    <answer><sentence><head action="nod"/>Of course. The librarians at the front desk are happy to help, or you can call us during opening hours.</sentence></answer>
  </intent>

  <intent id="about" title="who I am" follow-up="no">
    <pattern>who are you</pattern>
    <pattern>(robot|bot|machine|computer program|real|your name)</pattern>
    <pattern>are you (human|real)</pattern>
    <answer><sentence><gesture function="point-self"/>I'm the library's virtual assistant, a computer program.</sentence>
      <sentence><expression name="smile" intensity="0.4">I can answer questions about the library</expression>, and the staff at the front desk can help with everything else.</sentence></answer>
  </intent>

  <intent id="help" title="what I can help with" follow-up="no">
    <pattern>what can you (do|help)</pattern>
    <pattern>(help|assist|assistance)</pattern>
    <answer><sentence><gesture function="enumeration"/>I can tell you our opening hours, how to get a card and renew your books, about fines, computers, printing, rooms and events, and where to find things.</sentence>
      <sentence>What would you like to know?</sentence></answer>
  </intent>

  <intent id="thanks" title="thanks" follow-up="no">
    <pattern>~thanks</pattern>
    <answer><sentence><expression name="smile" intensity="0.6">You're very welcome.</expression> Is there anything else?</sentence></answer>
    <answer><sentence><head action="nod"/><expression name="smile" intensity="0.5">My pleasure.</expression> Anything else I can do?</sentence></answer>
  </intent>

  <intent id="bye" title="saying goodbye" closes="yes" follow-up="no">
    <pattern>~bye</pattern>
    <answer><sentence><gesture function="farewell"/>Goodbye! <expression name="smile" intensity="0.5">Come back soon.</expression></sentence></answer>
  </intent>

  <intent id="yes" title="yes" follow-up="no">
    <pattern>~yes</pattern>
    <answer><sentence><head action="nod"/>Good. What else would you like to know?</sentence></answer>
  </intent>

  <intent id="no" title="no" follow-up="no">
    <pattern>~no</pattern>
    <answer><sentence>All right. <head action="nod"/>Is there anything else I can help you with?</sentence></answer>
  </intent>

  <recipe id="renew">
    <step id="ask-card">
      <say><sentence><head action="nod"/>I can renew your loans for another three weeks.</sentence>
        <sentence>Do you have your library card with you?</sentence></say>
      <on slot="card-number" next="done"/>
      <on intent="yes" next="ask-number"/>
      <on intent="no" next="no-card"/>
      <retry>Do you have your library card, yes or no?</retry>
    </step>
    <step id="ask-number">
      <say>Please read me the number under the barcode on the back of the card.</say>
      <on slot="card-number" next="done"/>
      <retry>The card number has between six and fourteen digits. Could you read them to me one by one?</retry>
      <retry>I still did not get a number. Could you type it instead?</retry>
    </step>
    <step id="no-card">
      <say>No problem. I can find your account with your name and date of birth at the front desk, or you can renew online with your card number later.</say>
    </step>
    <step id="done">
      <say><sentence><expression name="smile" intensity="0.5">Thank you.</expression> Everything on card {card-number} is renewed for three more weeks.</sentence>
        <sentence>Is there anything else?</sentence></say>
    </step>
  </recipe>
</recipes>

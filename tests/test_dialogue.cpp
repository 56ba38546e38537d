// The help desk's dialogue (dialogue/): the sample recipes in English and Mandarin understood
// as a visitor would expect — intents and filled from questions worded many ways, follow-ups
// that keep the topic, the renewal recipe step by step (and in one breath), breaking away from
// it, clarifications, and inputs nobody wrote a pattern for, which get the fallback and never a
// crash. Every answer the recipes can give goes through the pipeline's parse stage and names
// only expressions and gestures the avatar has. Broken recipe files are refused naming the
// file, the line and what was expected.
#include <QtTest>

#include <fstream>
#include <random>
#include <set>

#include "dialogue/conversation.h"
#include "dialogue/recipes.h"
#include "fixtures/sample_files.h"
#include "motiondb/schema.h"
#include "runtime/face/face_knowledge.h"
#include "runtime/pipeline/stages.h"
#include "test_support.h"

using namespace avatara;
using namespace avatara::dialogue;

namespace {

const RecipeBook& library() {
  static const RecipeBook book = [] {
    auto loaded = loadRecipeBook(test::sourcePath("samples/dialogue/library"));
    if (!loaded) qFatal("%s", loaded.error().message.c_str());
    return std::move(loaded).value();
  }();
  return book;
}

// The intent one utterance gets in a fresh conversation.
Turn firstTurn(const std::string& language, const std::string& utterance) {
  Conversation c(library(), language);
  return c.respond(utterance);
}

std::string brokenLoad(const std::string& name, const std::string& text) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / name;
  std::ofstream(file) << text;
  auto loaded = loadRecipeSet(file);
  std::filesystem::remove(file);
  return loaded ? std::string() : loaded.error().message;
}

// Empty when the turn filled `slot` ("day=sunday"; empty: nothing to check) as expected, else
// what it filled instead.
QString slotMismatch(const Turn& turn, const QString& slot) {
  if (slot.isEmpty()) return {};
  const auto parts = slot.split('=');
  const auto filled = turn.filled.find(parts[0].toStdString());
  if (filled == turn.filled.end()) return "no " + parts[0] + " filled, expected " + slot;
  if (QString::fromStdString(filled->second) != parts[1]) return parts[0] + "=" + QString::fromStdString(filled->second) + ", expected " + slot;
  return {};
}

const char* kMinimal = R"(<recipes version="1" lang="en">
  <moment id="fallback"><answer>Sorry?</answer></moment>
)";

}  // namespace

class DialogueTest : public QObject {
  Q_OBJECT

 private slots:
  void sampleDesksHaveTheSameIntentsInBothLanguages() {
    const RecipeSet* en = library().language("en");
    const RecipeSet* zh = library().language("zh");
    QVERIFY(en && zh);
    QVERIFY2(en->intents.size() >= 25, qPrintable(QString::number(en->intents.size())));
    std::set<std::string> enIds, zhIds;
    for (const Intent& i : en->intents) enIds.insert(i.id);
    for (const Intent& i : zh->intents) zhIds.insert(i.id);
    QCOMPARE(enIds, zhIds);
  }

  void englishQuestionsFindTheirIntents_data() {
    QTest::addColumn<QString>("utterance");
    QTest::addColumn<QString>("intent");
    QTest::addColumn<QString>("slot");  // slot=value, or empty
    QTest::newRow("hours") << "When are you open?" << "hours" << "";
    QTest::newRow("hours day") << "what time do you open on Sunday" << "hours" << "day=sunday";
    QTest::newRow("hours closing") << "What time do you close today?" << "hours" << "day=today";
    QTest::newRow("hours short") << "opening hours saturday" << "hours" << "day=saturday";
    QTest::newRow("greeting") << "Hello!" << "greeting" << "";
    QTest::newRow("greeting hi") << "hi" << "greeting" << "";
    QTest::newRow("greeting and question") << "Hi, when does the library close?" << "hours" << "";
    QTest::newRow("location") << "Where is the library?" << "location" << "";
    QTest::newRow("address") << "What's your address" << "location" << "";
    QTest::newRow("join") << "How do I get a library card?" << "join" << "";
    QTest::newRow("lost card") << "I lost my card" << "lost-card" << "";
    QTest::newRow("renew") << "Can I renew my books?" << "renew/ask-card" << "";
    QTest::newRow("borrow") << "How many books can I borrow?" << "borrow" << "";
    QTest::newRow("fines") << "My books are overdue, is there a fine?" << "fines" << "";
    QTest::newRow("section") << "Where can I find the newspapers?" << "find-section" << "section=newspapers";
    QTest::newRow("children section") << "where are the picture books" << "find-section" << "section=children";
    QTest::newRow("wifi") << "What is the wifi password?" << "wifi" << "";
    QTest::newRow("printing") << "Can I print something here?" << "printing" << "";
    QTest::newRow("rooms") << "I'd like to book a study room" << "rooms" << "";
    QTest::newRow("toilets") << "Where are the toilets, please?" << "toilets" << "";
    QTest::newRow("bye") << "Thanks, goodbye" << "bye" << "";
    QTest::newRow("thanks") << "Thank you very much" << "thanks" << "";
    QTest::newRow("about") << "Are you a robot?" << "about" << "";
    QTest::newRow("bus") << "Which bus goes there?" << "transport" << "";
    QTest::newRow("ebooks") << "Do you have e-books?" << "ebooks" << "";
    QTest::newRow("human") << "I want to talk to a real person" << "human" << "";
    QTest::newRow("shouting") << "WHERE ARE THE TOILETS" << "toilets" << "";
  }
  void englishQuestionsFindTheirIntents() {
    QFETCH(QString, utterance);
    QFETCH(QString, intent);
    QFETCH(QString, slot);
    const Turn turn = firstTurn("en", utterance.toStdString());
    QCOMPARE(QString::fromStdString(turn.intent), intent);
    const QString wrongSlot = slotMismatch(turn, slot);
    QVERIFY2(wrongSlot.isEmpty(), qPrintable(wrongSlot));
    QVERIFY(turn.script.starts_with("<script version=\"1\" lang=\"en\">"));
    QVERIFY(!turn.text.empty());
  }

  void mandarinQuestionsFindTheirIntents_data() {
    QTest::addColumn<QString>("utterance");
    QTest::addColumn<QString>("intent");
    QTest::addColumn<QString>("slot");
    QTest::newRow("hours") << "图书馆几点开门？" << "hours" << "";
    QTest::newRow("hours day") << "星期天几点开门" << "hours" << "day=sunday";
    QTest::newRow("hours weekend") << "周末开放吗" << "hours" << "day=weekend";
    QTest::newRow("greeting") << "你好" << "greeting" << "";
    QTest::newRow("location") << "请问图书馆在哪里？" << "location" << "";
    QTest::newRow("join") << "我想办一张借书证" << "join" << "";
    QTest::newRow("lost card") << "我的借书证丢了" << "lost-card" << "";
    QTest::newRow("renew") << "我想续借" << "renew/ask-card" << "";
    QTest::newRow("fines") << "书过期了要罚款吗" << "fines" << "";
    QTest::newRow("toilets") << "洗手间在哪儿？" << "toilets" << "";
    QTest::newRow("wifi") << "无线网络的密码是什么" << "wifi" << "";
    QTest::newRow("section") << "报纸在哪里" << "find-section" << "section=newspapers";
    QTest::newRow("bye") << "谢谢，再见" << "bye" << "";
    QTest::newRow("full-width") << "ＷＩＦＩ密码" << "wifi" << "";
  }
  void mandarinQuestionsFindTheirIntents() {
    QFETCH(QString, utterance);
    QFETCH(QString, intent);
    QFETCH(QString, slot);
    const Turn turn = firstTurn("zh", utterance.toStdString());
    QCOMPARE(QString::fromStdString(turn.intent), intent);
    const QString wrongSlot = slotMismatch(turn, slot);
    QVERIFY2(wrongSlot.isEmpty(), qPrintable(wrongSlot));
    // Chinese in, Chinese out.
    QVERIFY(turn.script.starts_with("<script version=\"1\" lang=\"zh\">"));
    QVERIFY(QString::fromStdString(turn.text).contains(QRegularExpression("[\\x{4e00}-\\x{9fff}]")));
  }

  void theSlotChoosesTheAnswer() {
    const Turn sunday = firstTurn("en", "are you open on sunday?");
    QVERIFY2(sunday.text.find("noon") != std::string::npos, sunday.text.c_str());
    const Turn monday = firstTurn("en", "are you open on monday?");
    QVERIFY2(monday.text.find("On Monday we are open") != std::string::npos, monday.text.c_str());
    const Turn zh = firstTurn("zh", "星期六几点关门");
    QVERIFY2(zh.text.find("星期六我们上午十点开门") != std::string::npos, zh.text.c_str());
  }

  void aFollowUpKeepsTheTopic() {
    Conversation c(library(), "en");
    QCOMPARE(c.respond("When are you open?").intent, std::string("hours"));
    const Turn sunday = c.respond("And on Sunday?");
    QCOMPARE(sunday.intent, std::string("hours"));
    QCOMPARE(sunday.filled.at("day"), std::string("sunday"));
    Conversation zh(library(), "zh");
    QCOMPARE(zh.respond("几点开门").intent, std::string("hours"));
    QCOMPARE(zh.respond("那星期天呢？").filled.at("day"), std::string("sunday"));
  }

  void theRenewalRecipeAsksForWhatItNeeds() {
    Conversation c(library(), "en");
    Turn t = c.respond("I'd like to renew my books");
    QCOMPARE(t.intent, std::string("renew/ask-card"));
    QCOMPARE(t.recipe, std::string("renew"));
    t = c.respond("yes I have it here");
    QCOMPARE(t.intent, std::string("renew/ask-number"));
    t = c.respond("hmm, wait");  // not a number: asked again
    QCOMPARE(t.intent, std::string("renew/ask-number"));
    QVERIFY(t.text.find("six and fourteen digits") != std::string::npos);
    t = c.respond("it's two nine three eight four four one zero");
    QCOMPARE(t.intent, std::string("renew/done"));
    QCOMPARE(t.filled.at("card-number"), std::string("29384410"));
    QVERIFY2(t.text.find("card 2 9 3 8 4 4 1 0 is renewed") != std::string::npos, t.text.c_str());
    QVERIFY(t.recipe.empty());
    // The conversation goes on after the recipe.
    QCOMPARE(c.respond("where are the toilets").intent, std::string("toilets"));
  }

  void aRecipeSkipsWhatTheVisitorAlreadySaid() {
    Conversation c(library(), "en");
    const Turn t = c.respond("please renew my loans, my card number is 29384410");
    QCOMPARE(t.intent, std::string("renew/done"));
    QVERIFY(t.text.find("2 9 3 8 4 4 1 0") != std::string::npos);
    Conversation zh(library(), "zh");
    const Turn z = zh.respond("我要续借，证号是29384410");
    QCOMPARE(z.intent, std::string("renew/done"));
    QVERIFY2(z.text.find("二九三八四四一零") != std::string::npos, z.text.c_str());
  }

  void anotherSubjectBreaksAwayFromARecipe() {
    Conversation c(library(), "en");
    QCOMPARE(c.respond("can I renew my books").intent, std::string("renew/ask-card"));
    const Turn t = c.respond("actually, where are the toilets?");
    QCOMPARE(t.intent, std::string("toilets"));
    QVERIFY(t.recipe.empty());
    // No longer in the recipe: a number now is no card number.
    QCOMPARE(c.respond("no").intent, std::string("no"));
  }

  void aRecipeLetsGoAfterItsRetries() {
    Conversation c(library(), "zh");
    QCOMPARE(c.respond("续借").intent, std::string("renew/ask-card"));
    QCOMPARE(c.respond("带了").intent, std::string("renew/ask-card"));  // neither yes nor no as written: asked again
    QCOMPARE(c.respond("嗯嗯").intent, std::string("renew/ask-number"));
    QCOMPARE(c.respond("等一下").intent, std::string("renew/ask-number"));
    QCOMPARE(c.respond("稍等").intent, std::string("renew/ask-number"));
    const Turn t = c.respond("啊");
    QCOMPARE(t.intent, std::string("abandon"));
    QVERIFY(t.recipe.empty());
  }

  void aNearMissIsClarified() {
    Conversation c(library(), "en");
    // "how long" without "borrow": most of a two-term pattern.
    const Turn ask = c.respond("how long");
    QCOMPARE(ask.intent, std::string("clarify"));
    QVERIFY2(ask.text.find("Did you mean") != std::string::npos, ask.text.c_str());
    const Turn yes = c.respond("yes");
    QCOMPARE(yes.intent, std::string("borrow"));
  }

  void inputsNoRecipeExpectsGetTheFallback() {
    std::mt19937 random(7);
    std::vector<std::string> inputs = {"", "   ", "asdfghjkl", "!!!???", "🙂🙂🙂", "the", "\xff\xfe\x80 broken utf-8",
                                       std::string(100000, 'x'), "1234", "萝卜白菜", "<script>alert(1)</script>"};
    for (int n = 0; n < 200; ++n) {
      std::string noise;
      for (int k = 0, len = int(random() % 40); k < len; ++k) noise += char(random() % 256);
      inputs.push_back(noise);
    }
    for (const char* language : {"en", "zh"})
      for (const std::string& input : inputs) {
        Conversation c(library(), language);
        const Turn t = c.respond(input);
        QVERIFY(!t.script.empty());
        QVERIFY(!t.text.empty());
        if (input == "" || input == "asdfghjkl" || input == "萝卜白菜")
          QCOMPARE(t.intent, std::string("fallback"));
        // Whatever came in, the script is well-formed XML the pipeline can parse.
        pugi::xml_document d;
        QVERIFY2(d.load_string(t.script.c_str()), t.script.c_str());
      }
  }

  void theConversationHasItsMoments() {
    Conversation c(library(), "en");
    const Turn hello = c.arrive();
    QCOMPARE(hello.intent, std::string("arrive"));
    QVERIFY(hello.script.find("function=\"greeting\"") != std::string::npos);
    const Turn bye = c.respond("bye");
    QVERIFY(bye.ends);
    const Turn left = c.leave();
    QCOMPARE(left.intent, std::string("leave"));
    QVERIFY(left.ends);
    // Answers of equal condition take turns.
    Conversation f(library(), "en");
    const std::string first = f.respond("qwerty").text, second = f.respond("qwerty").text;
    QVERIFY(first != second);
    QVERIFY(f.setLanguage("zh"));
    QCOMPARE(f.language(), std::string("zh"));
    QVERIFY(!f.setLanguage("fr"));
  }

  // Every answer of both desks, through the parse stage with the avatar's expressions and the
  // database's gesture functions: nothing warned about, nothing unknown.
  void everyAnswerIsAScriptTheAvatarCanPerform() {
    pipeline::StageContext context = test::sampleStageContext(nullptr);
    const std::string face = test::sourcePath("samples/avatars/makehuman/face/");
    auto knowledge = face::loadFaceKnowledge(face + "action_units.xml", face + "expressions.xml", face + "visemes.xml");
    QVERIFY2(knowledge, knowledge ? "" : knowledge.error().message.c_str());
    for (const face::Expression& e : knowledge->expressions) context.expressions.push_back(e.name);
    context.gestureFunctions = motiondb::seededFunctionNames();
    auto parse = pipeline::makeParseStage(context, pugi::xml_node());
    QVERIFY(parse);
    std::size_t checked = 0;
    for (const auto& [language, set] : library().languages) {
      std::vector<std::pair<std::string, const Answer*>> answers;
      for (const Intent& i : set.intents)
        for (const Answer& a : i.answers) answers.push_back({i.id, &a});
      for (const auto& [id, list] : set.moments.answers)
        for (const Answer& a : list) answers.push_back({id, &a});
      for (const auto& [id, recipe] : set.recipes)
        for (const Step& s : recipe.steps)
          for (const Answer& a : s.prompts) answers.push_back({id + "/" + s.id, &a});
      for (const auto& [where, answer] : answers) {
        pipeline::Job job = pipeline::scriptJob("<script version=\"1\" lang=\"" + language + "\">" + answer->markup + "</script>",
                                                set.file.string() + ":" + std::to_string(answer->line));
        auto done = (*parse)->process(job);
        QVERIFY2(done, qPrintable(QString::fromStdString(where + ": " + (done ? "" : done.error().message))));
        if (!job.warnings.empty()) QFAIL(qPrintable(QString::fromStdString(where + ": " + job.warnings.front())));
        ++checked;
      }
    }
    QVERIFY(checked > 100);
  }

  void brokenRecipeFilesAreRefusedByLine_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    const QString m = kMinimal;
    QTest::newRow("not recipes") << "<script/>" << "expected a <recipes> file";
    QTest::newRow("malformed") << "<recipes version=\"1\" lang=\"en\"><intent" << "broken.xml:1";
    QTest::newRow("no fallback") << "<recipes version=\"1\" lang=\"en\"/>" << "no <moment id=\"fallback\">";
    QTest::newRow("unknown synonyms") << m + "<intent id=\"a\"><pattern>~nope</pattern><answer>x</answer></intent></recipes>"
                                      << "broken.xml:3: <pattern>: pattern '~nope': no <synonyms id=\"nope\">";
    QTest::newRow("unknown slot") << m + "<intent id=\"a\"><pattern>{day}</pattern><answer>x</answer></intent></recipes>"
                                  << "broken.xml:3: <pattern>: pattern '{day}': no <slot id=\"day\">";
    QTest::newRow("unclosed group") << m + "<intent id=\"a\"><pattern>(a|b</pattern><answer>x</answer></intent></recipes>"
                                    << "'(' without ')'";
    QTest::newRow("only optional") << m + "<intent id=\"a\"><pattern>[a]</pattern><answer>x</answer></intent></recipes>"
                                   << "at least one word that is not optional";
    QTest::newRow("bad markup") << m + "<intent id=\"a\"><pattern>a</pattern><answer>x <b>y</b></answer></intent></recipes>"
                                << "broken.xml:3: <b>: not script markup";
    QTest::newRow("answer slot") << m + "<intent id=\"a\"><pattern>a</pattern><answer>on {day}</answer></intent></recipes>"
                                 << "says {day}, but there is no <slot id=\"day\">";
    QTest::newRow("duplicate") << m + "<intent id=\"a\"><pattern>a</pattern><answer>x</answer></intent>\n"
                                      "<intent id=\"a\"><pattern>b</pattern><answer>y</answer></intent></recipes>"
                               << "broken.xml:4: <intent id=\"a\">: a second <intent> with id 'a'";
    QTest::newRow("no answer") << m + "<intent id=\"a\"><pattern>a</pattern></intent></recipes>" << "has neither an <answer> nor a recipe";
    QTest::newRow("unknown recipe") << m + "<intent id=\"a\" recipe=\"r\"><pattern>a</pattern></intent></recipes>"
                                    << "recipe=\"r\" names no <recipe>";
    QTest::newRow("unknown step") << m + "<recipe id=\"r\"><step id=\"s\"><say>x</say>\n<on intent=\"a\" next=\"t\"/></step></recipe>"
                                         "<intent id=\"a\"><pattern>a</pattern><answer>x</answer></intent></recipes>"
                                  << "broken.xml:4: <on>: next=\"t\" names no <step>";
    QTest::newRow("unknown intent") << m + "<recipe id=\"r\"><step id=\"s\"><say>x</say>\n<on intent=\"zz\"/></step></recipe></recipes>"
                                    << "broken.xml:4: <on>: intent=\"zz\" names no <intent>";
    QTest::newRow("misspelt attribute") << m + "<intent id=\"a\" titel=\"x\"><pattern>a</pattern><answer>x</answer></intent></recipes>"
                                        << "titel";
    QTest::newRow("bad digits") << m + "<slot id=\"n\" type=\"number\" digits=\"9-3\"/></recipes>" << "attribute 'digits' must be a range";
    QTest::newRow("mixed") << m + "<intent id=\"a\"><pattern>a</pattern><answer>x<sentence>y</sentence></answer></intent></recipes>"
                           << "mixes <sentence> elements with text";
  }
  void brokenRecipeFilesAreRefusedByLine() {
    QFETCH(QString, text);
    QFETCH(QString, expected);
    const std::string message = brokenLoad("broken.xml", text.toStdString());
    QVERIFY2(!message.empty(), "loaded");
    QVERIFY2(QString::fromStdString(message).contains(expected), message.c_str());
    QVERIFY2(message.find("broken.xml") != std::string::npos, message.c_str());
  }

  void aFolderNeedsRecipes() {
    QVERIFY(!loadRecipeBook("/nonexistent/recipes"));
    const auto empty = std::filesystem::temp_directory_path() / "avatara-empty-recipes";
    std::filesystem::create_directories(empty);
    auto loaded = loadRecipeBook(empty);
    QVERIFY(!loaded);
    QVERIFY(loaded.error().message.find("holds no recipe files") != std::string::npos);
  }
};

QTEST_GUILESS_MAIN(DialogueTest)
#include "test_dialogue.moc"

#include "runtime/pipeline/bml_realiser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "runtime/pipeline/bml_timing.h"
#include "runtime/pipeline/pipeline.h"
#include "runtime/pipeline/schedule.h"

namespace avatara::pipeline {

namespace {

using pugi::xml_node;
using bml::Shape;

// A behaviour's points when the file times only some: seconds relative to each other, in the
// order start, ready, strokeStart, stroke, strokeEnd, relax, end. They are the shapes the
// compile stage gives scripts' behaviours (schedule.h), so BML and scripts look alike.
Shape shapeOf(std::string_view type) {
  if (type == "gesture") return {-0.6, -0.2, -0.1, 0.0, 0.1, 0.3, 0.8};
  if (type == "head") return {0.0, 0.1, 0.15, 0.2, 0.3, 0.5, 0.7};
  if (type == "expression") return {0.0, 0.35, 0.35, 0.35, 1.35, 1.35, 1.7};
  if (type == "gaze") return {0.0, 0.15, 0.15, 0.15, 1.85, 1.85, 2.0};
  return {};  // an interrupt is a moment
}

struct Item {
  xml_node node;
  bool speech = false;
  std::string type;
  std::map<std::string, double> times;  // solved
  double localStart = 0;                // a speech's first word from its audio's start
  bool dropped = false;
  double cutAt = std::numeric_limits<double>::infinity();
};

struct Block {
  std::string id, composition, where;
  std::vector<std::string> after;
  std::vector<Item> items;
  double start = 0, end = 0;
};

void cut(Block& block, double t) {
  for (Item& item : block.items) {
    if (item.dropped) continue;
    if (item.times.at("start") >= t - 1e-6) {
      item.dropped = true;
      continue;
    }
    item.cutAt = std::min(item.cutAt, t);
    if (!item.speech)
      for (auto& [point, time] : item.times) time = std::min(time, t);
  }
}

double wordStart(const xml_node& w) { return w.attribute("start").as_double(); }

// The block's speeches and behaviours as a timing problem, solved from `start`.
Status solveBlock(Block& block) {
  bml::TimingProblem problem;
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < block.items.size(); ++i) {
    Item& item = block.items[i];
    bml::TimedBehaviour b;
    b.id = item.node.attribute("bml-id").value();
    b.where = item.node.attribute("where").value();
    if (item.speech) {
      std::map<std::string, double> points;
      const double audioStart = item.node.attribute("start").as_double();
      std::map<std::string, double> wordStarts, wordEnds;
      xml_node first = item.node.child("word"), last;
      for (xml_node w : item.node.children("word")) {
        wordStarts[w.attribute("id").value()] = wordStart(w) - audioStart;
        wordEnds[w.attribute("id").value()] = w.attribute("end").as_double() - audioStart;
        last = w;
      }
      item.localStart = first ? wordStart(first) - audioStart : 0.0;
      points["start"] = item.localStart;
      points["end"] = last ? last.attribute("end").as_double() - audioStart : item.localStart;
      for (xml_node s : item.node.children("sync-point")) {
        const std::string word = s.attribute("word").value();
        if (word.empty()) continue;
        const bool atEnd = std::string_view(s.attribute("edge").value()) == "end";
        points[s.attribute("name").value()] = atEnd ? wordEnds[word] : wordStarts[word];
      }
      b.rigid = std::move(points);
    } else {
      b.shape = shapeOf(item.type);
    }
    index[b.id] = i;
    problem.behaviours.push_back(std::move(b));
  }
  for (std::size_t i = 0; i < block.items.size(); ++i) {
    for (xml_node c : block.items[i].node.children("constraint")) {
      bml::TimingConstraint constraint;
      const std::string_view kind = c.attribute("kind").value();
      constraint.kind = kind == "before"  ? bml::TimingConstraint::Kind::Before
                        : kind == "after" ? bml::TimingConstraint::Kind::After
                                          : bml::TimingConstraint::Kind::Equal;
      constraint.point = {i, c.attribute("point").value()};
      if (c.attribute("time")) {
        constraint.time = c.attribute("time").as_double();
      } else {
        auto target = index.find(c.attribute("ref").value());
        if (target == index.end()) continue;  // the reader warned
        constraint.reference = {target->second, c.attribute("ref-point").value()};
      }
      constraint.offset = c.attribute("offset").as_double();
      constraint.where = c.attribute("where").value();
      problem.constraints.push_back(std::move(constraint));
    }
  }
  AVATARA_TRY(times, bml::solveTiming(problem, block.start));
  block.end = block.start;
  for (std::size_t i = 0; i < block.items.size(); ++i) {
    block.items[i].times = std::move(times[i]);
    block.end = std::max(block.end, block.items[i].times.at("end"));
  }
  return success();
}

std::string seconds(double t) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << t << " s";
  return s.str();
}

// A warning for what the file times that the realisation follows only in part.
void approximations(const Item& item, std::vector<std::string>& warnings) {
  std::set<std::string> given;
  for (xml_node c : item.node.children("constraint")) given.insert(c.attribute("point").value());
  const std::string who = std::string(item.node.attribute("where").value()) + ": <" + item.type + " id=\"" +
                          item.node.attribute("bml-id").value() + "\">: ";
  auto others = [&](std::initializer_list<const char*> exact) {
    std::string rest;
    for (const std::string& p : given)
      if (std::none_of(exact.begin(), exact.end(), [&](const char* e) { return p == e; })) rest += (rest.empty() ? "" : ", ") + p;
    return rest;
  };
  // Given points before the performance begins are moved to its start.
  for (const std::string& p : given)
    if (item.times.count(p) && item.times.at(p) < -1.0 / 60.0) {
      warnings.push_back(who + "its " + p + " is at " + seconds(item.times.at(p)) + ", before the performance begins; it is at 0");
      break;
    }
  if (item.type == "gesture") {
    if (const std::string rest = others({"stroke"}); !rest.empty())
      warnings.push_back(who + "only its stroke is placed exactly (at " + seconds(item.times.at("stroke")) + "); for its " + rest +
                         " the motion unit's own preparation and retraction are used");
  } else if (item.type == "head") {
    const std::string action = item.node.attribute("action").value();
    if (action != "nod" && action != "shake") return;
    if (const std::string rest = others({"start", "end"}); !rest.empty() && given.size() > 1)
      warnings.push_back(who + "the " + action + " runs from its start to its end; its " + rest + " are approximate");
  } else if (item.type == "gaze") {
    if (const std::string rest = others({"start", "end"}); !rest.empty())
      warnings.push_back(who + "the eyes arrive 0.15 s after its start and leave at its end; its " + rest + " are approximate");
  }
}

// Moves a speech's utterance by `shift` seconds, cutting what is heard from `cutAt` on.
void moveUtterance(xml_node u, double shift, double cutAt) {
  auto moved = [&](xml_node n, const char* a) { n.attribute(a) = n.attribute(a).as_double() + shift; };
  for (xml_node n = u.first_child(); n;) {
    xml_node next = n.next_sibling();
    const std::string_view name = n.name();
    if (name == "word" || name == "viseme" || name == "phoneme") {
      moved(n, "start");
      if (n.attribute("end")) moved(n, "end");
      if (n.attribute("start").as_double() >= cutAt - 1e-6 && name != "word") u.remove_child(n);
      else if (n.attribute("end") && n.attribute("end").as_double() > cutAt) n.attribute("end") = cutAt;
      if (name == "word" && n.attribute("start").as_double() >= cutAt - 1e-6) n.append_attribute("cut") = 1;
    }
    n = next;
  }
  // Cut words go from the tree; a pause or behaviour naming them is left without effect.
  for (xml_node w = u.child("word"); w;) {
    xml_node next = w.next_sibling("word");
    if (w.attribute("cut")) u.remove_child(w);
    w = next;
  }
  moved(u, "start");
  moved(u, "end");
  if (u.attribute("end").as_double() > cutAt) u.attribute("end") = cutAt;
}

}  // namespace

Status realiseBml(Job& job, Schedule& schedule) {
  xml_node performance = job.tree->child("performance");
  std::vector<Block> blocks;
  std::map<std::string, std::size_t> blockIndex;
  for (xml_node b : performance.children("block")) {
    Block block;
    block.id = b.attribute("id").value();
    block.composition = b.attribute("composition").value();
    block.where = b.attribute("where").value();
    std::istringstream after(b.attribute("after").value());
    for (std::string id; after >> id;) block.after.push_back(id);
    blockIndex[block.id] = blocks.size();
    blocks.push_back(std::move(block));
  }
  for (xml_node n : performance.children()) {
    const std::string_view name = n.name();
    if (name != "utterance" && name != "behaviour") continue;
    auto b = blockIndex.find(n.attribute("block").value());
    if (b == blockIndex.end()) continue;
    Item item;
    item.node = n;
    item.speech = name == "utterance";
    item.type = item.speech ? "speech" : n.attribute("type").value();
    blocks[b->second].items.push_back(std::move(item));
  }

  for (std::size_t k = 0; k < blocks.size(); ++k) {
    Block& block = blocks[k];
    block.start = 0.0;
    if (block.composition == "append")
      for (std::size_t j = 0; j < k; ++j) block.start = std::max(block.start, blocks[j].end);
    for (const std::string& id : block.after) {
      auto j = blockIndex.find(id);
      if (j == blockIndex.end() || j->second >= k) {
        job.warnings.push_back(block.where + ": block '" + block.id + "' is to follow block '" + id +
                               "', which is not before it in the file; it starts as the others allow");
        continue;
      }
      block.start = std::max(block.start, blocks[j->second].end);
    }
    if (block.composition == "replace")
      for (std::size_t j = 0; j < k; ++j) cut(blocks[j], block.start);
    AVATARA_CHECK(solveBlock(block));
    for (const Item& item : block.items) {
      if (item.type != "interrupt") continue;
      const std::string target = item.node.attribute("target").value();
      auto j = blockIndex.find(target);
      if (j == blockIndex.end() || j->second >= k) {
        job.warnings.push_back(std::string(item.node.attribute("where").value()) + ": <interrupt id=\"" +
                               item.node.attribute("bml-id").value() + "\">: there is no block '" + target +
                               "' before it to interrupt");
        continue;
      }
      cut(blocks[j->second], item.times.at("start"));
    }
  }

  // Speech first: where it is heard decides the performance's length and audio.
  double end = 0.0;
  std::vector<std::pair<double, double>> heard;  // new spans, for overlaps
  const speech::Speech old = job.audio ? *job.audio : speech::Speech{};
  speech::Speech audio;
  audio.sampleRate = old.sampleRate;
  for (Block& block : blocks) {
    for (Item& item : block.items) {
      if (item.dropped && item.speech) {
        performance.remove_child(item.node);
        continue;
      }
      if (item.dropped) continue;
      if (!item.speech) {
        if (item.type != "interrupt") end = std::max(end, item.times.at("end"));
        continue;
      }
      xml_node u = item.node;
      const double oldStart = u.attribute("start").as_double(), oldEnd = u.attribute("end").as_double();
      const double newStart = std::max(0.0, item.times.at("start") - item.localStart);
      const double shift = newStart - oldStart;
      moveUtterance(u, shift, item.cutAt);
      const double newEnd = u.attribute("end").as_double();
      for (const auto& [a, b] : heard)
        if (newStart < b - 1e-3 && newEnd > a + 1e-3)
          job.warnings.push_back(std::string(u.attribute("where").value()) + ": <speech id=\"" + u.attribute("bml-id").value() +
                                 "\"> is heard from " + seconds(newStart) + " to " + seconds(newEnd) +
                                 " while another speech is; the voices are mixed and the lips follow both");
      heard.push_back({newStart, newEnd});
      end = std::max(end, newEnd);
      if (old.sampleRate == 0) continue;
      const auto sample = [&](double t) { return std::size_t(std::max(0.0, std::round(t * old.sampleRate))); };
      const std::size_t from = std::min(sample(oldStart), old.samples.size());
      const std::size_t to = std::min(sample(oldStart + (newEnd - newStart)), std::min(sample(oldEnd), old.samples.size()));
      const std::size_t at = sample(newStart);
      if (audio.samples.size() < at + (to - from)) audio.samples.resize(at + (to - from), 0);
      for (std::size_t i = from; i < to; ++i) {
        const int mixed = int(audio.samples[at + i - from]) + int(old.samples[i]);
        audio.samples[at + i - from] = std::int16_t(std::clamp(mixed, -32768, 32767));
      }
      for (const speech::SpeechEvent& e : old.events)
        if (e.sample >= from && e.sample < to) {
          speech::SpeechEvent moved = e;
          moved.sample = e.sample - from + at;
          audio.events.push_back(std::move(moved));
        }
    }
  }
  if (old.sampleRate) {
    std::stable_sort(audio.events.begin(), audio.events.end(), [](const auto& a, const auto& b) { return a.sample < b.sample; });
    *job.audio = std::move(audio);
  }

  for (Block& block : blocks) {
    for (Item& item : block.items) {
      if (item.speech) continue;
      xml_node n = item.node;
      if (item.dropped) {
        n.append_attribute("dropped") = 1;  // replaced or interrupted before it began
        continue;
      }
      // The solved times stay in the tree, for tools and tests that ask where each landed.
      xml_node solved = n.append_child("solved");
      for (std::string_view p : bml::kSyncPoints) solved.append_attribute(std::string(p).c_str()) = item.times.at(std::string(p));
      if (item.type == "interrupt") continue;
      approximations(item, job.warnings);
      auto at = [&](const char* point) { return std::max(0.0, item.times.at(point)); };
      const bool persistent = n.attribute("persistent").as_bool() && !std::isfinite(item.cutAt);
      const double finish = persistent ? std::max(end, at("end")) : at("end");
      if (item.type == "expression") {
        const double relax = persistent ? finish : at("relax");
        schedule.expressions.push_back({n.attribute("name").value(), n.attribute("intensity").as_float(1.0f), at("start"),
                                        std::min(at("ready"), relax), relax, finish});
      } else if (item.type == "gesture") {
        schedule.gestures.push_back({n.attribute("function").value(), at("start"), at("stroke"), finish, 1.0f});
      } else if (item.type == "head") {
        ScheduledMovement m{n.attribute("action").value(), at("start"), at("stroke"), finish, n.attribute("intensity").as_float(1.0f)};
        m.repetitions = n.attribute("repetitions").as_int(0);
        schedule.head.push_back(std::move(m));
      } else if (item.type == "gaze") {
        schedule.gaze.push_back({n.attribute("target").value(), at("start"), at("ready"), finish, n.attribute("intensity").as_float(1.0f)});
      }
    }
  }
  schedule.duration = std::max(schedule.duration, end);
  return success();
}

}  // namespace avatara::pipeline

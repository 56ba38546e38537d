#include "runtime/pipeline/streaming.h"

#include <deque>
#include <sstream>

#include "runtime/core/xml_file.h"
#include "runtime/pipeline/stages.h"

namespace avatara::pipeline {

namespace {

const char* const kTimeAttributes[] = {"start", "end", "stroke", "approach", "peak", "relax"};

}  // namespace

void appendShifted(pugi::xml_node into, const pugi::xml_node& protocol, double offset) {
  for (pugi::xml_node command : protocol.children()) {
    pugi::xml_node copy = into.append_copy(command);
    for (const char* a : kTimeAttributes)
      if (pugi::xml_attribute attribute = copy.attribute(a)) attribute = attribute.as_double() + offset;
  }
}

Result<StreamSummary> streamScript(Pipeline& pipeline, const std::string& scriptText, const std::string& source,
                                   const SentenceSink& sink, std::size_t inFlight) {
  AVATARA_TRY(xml, XmlFile::parse(scriptText, source));
  const pugi::xml_node root = xml.root();
  // One job per sentence of an Avatara script; anything else (BML) is one job.
  std::vector<std::string> sentences;
  if (std::string_view(root.name()) == "script") {
    for (pugi::xml_node sentence : root.children("sentence")) {
      std::ostringstream one;
      one << "<script version=\"1\" lang=\"" << root.attribute("lang").as_string("en") << "\">";
      sentence.print(one, "", pugi::format_raw);
      one << "</script>";
      sentences.push_back(one.str());
    }
  } else {
    sentences.push_back(scriptText);
  }

  StreamSummary summary;
  std::deque<std::future<Result<Job>>> pending;
  std::size_t next = 0;
  auto fill = [&] {
    while (next < sentences.size() && pending.size() < std::max<std::size_t>(inFlight, 1)) {
      pending.push_back(pipeline.submit(scriptJob(std::move(sentences[next]), source)));
      sentences[next].clear();
      sentences[next].shrink_to_fit();
      ++next;
    }
  };
  fill();
  while (!pending.empty()) {
    auto job = pending.front().get();
    pending.pop_front();
    fill();
    if (!job) return job.error();
    const pugi::xml_node protocol = job->tree->document_element();
    AVATARA_CHECK(sink(*job, protocol, summary.duration));
    summary.duration += std::max(protocol.attribute("duration").as_double(), job->audio ? job->audio->duration() : 0.0);
    summary.warnings.insert(summary.warnings.end(), job->warnings.begin(), job->warnings.end());
    ++summary.sentences;
  }
  return summary;
}

}  // namespace avatara::pipeline

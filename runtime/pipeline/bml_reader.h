// BML 1.0 → the performance tree, for the parse stage. Each <speech> becomes an utterance whose
// words the voice will time; every behaviour becomes a <behaviour> at the performance's level
// carrying its timing constraints as written (absolute times, references to another behaviour's
// sync points with offsets, <constraint> blocks), which the compile stage solves once the words
// have times (bml_realiser.h). Blocks are kept in order with their composition.
//
// What the avatar cannot do is warned about where it is written: every element, lexeme and
// attribute that is not realised, or realised only in part, names the behaviour and its line
// (docs/script.md has the table).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "runtime/core/result.h"

namespace avatara {
class XmlFile;
}

namespace avatara::pipeline::bml {

// What the reader needs of the parse stage: words spoken into utterances (with its reading of
// Mandarin and its limits), and warnings with positions.
class SpeechWriter {
 public:
  virtual ~SpeechWriter() = default;
  // A new utterance for a <speech>; its words are numbered on from those before ("w<N>").
  virtual pugi::xml_node beginSpeech(const std::string& language) = 0;
  virtual void speak(const pugi::xml_node& text, const std::string& value) = 0;
  virtual Status endSpeech(const pugi::xml_node& speech) = 0;  // the sentence limit
  virtual std::size_t wordsSpoken() const = 0;
  virtual void warn(const pugi::xml_node& node, const std::string& what) = 0;
};

struct KnownNames {
  const std::vector<std::string>& expressions;  // empty: unchecked
  const std::vector<std::string>& functions;
  // Whether the pipeline plays recordings (a RecordingReader), and the folder a <speech>'s
  // prerecorded <description> names its file from (the BML file's).
  bool playsRecordings = false;
  std::filesystem::path folder;
};

// `root` is <bml>, or a wrapper of <bml> blocks (SmartBody's <act>).
Status readBml(const XmlFile& xml, const pugi::xml_node& root, pugi::xml_node performance, SpeechWriter& writer,
               const KnownNames& names);

// The local name of an element or attribute ("bmla:interrupt" → "interrupt").
std::string_view localName(std::string_view name);

}  // namespace avatara::pipeline::bml

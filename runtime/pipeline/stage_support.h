// What the built-in stages share: text helpers for words in the performance tree, and the base
// that holds a stage's name.
#pragma once

#include <algorithm>
#include <cctype>
#include <string>

#include "runtime/core/text.h"
#include "runtime/pipeline/pipeline.h"

namespace avatara::pipeline {

// A word's text without the punctuation around it (kept for speaking, not for matching).
inline std::string bareWord(const std::string& token) {
  std::size_t a = 0, b = token.size();
  while (a < b && std::ispunct(static_cast<unsigned char>(token[a])) && token[a] != '\'') ++a;
  while (b > a && std::ispunct(static_cast<unsigned char>(token[b - 1])) && token[b - 1] != '\'') --b;
  return token.substr(a, b - a);
}

class NamedStage : public PipelineStage {
 public:
  explicit NamedStage(std::string name) : name_(std::move(name)) {}
  const std::string& name() const override { return name_; }

 private:
  std::string name_;
};

}  // namespace avatara::pipeline

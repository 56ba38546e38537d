// Every attribute of the avatar description format that names a file
// (docs/avatar-description.md): what "Save As" copies and what a package carries.
#pragma once

namespace avatara::model {

struct FileAttribute {
  const char* element;
  const char* attribute;
};
inline constexpr FileAttribute kFileAttributes[] = {
    {"mesh", "src"},          {"material", "texture"},      {"face", "muscles"},         {"face", "action-units"},
    {"face", "expressions"},  {"face", "visemes"},          {"skeleton", "template"},    {"skeleton", "joint-maps"},
    {"phonemes", "src"},      {"behaviour-rules", "src"},   {"reading", "src"},          {"reading", "words"},
    {"viseme-classifier", "src"},
};

}  // namespace avatara::model

// The shape shared by edits that put one thing of the document (a rotator, the sphincter, a
// marker, a landmark) from one value to another: undo puts `before` back; the edits of one
// gesture (a drag, a typed value) on the same thing merge into one step, and a step that
// returns the thing to where it started is dropped.
#pragma once

#include <concepts>
#include <string>

#include <QUndoCommand>

namespace avatara::editor {

class AvatarDocument;

template <typename Value>
class GestureCommand : public QUndoCommand {
 public:
  GestureCommand(AvatarDocument* document, std::string key, Value before, Value after, int gesture, const QString& text)
      : QUndoCommand(text), document_(document), key_(std::move(key)), before_(std::move(before)), after_(std::move(after)), gesture_(gesture) {}

  void undo() override { apply(*document_, before_); }
  void redo() override { apply(*document_, after_); }

  bool mergeWith(const QUndoCommand* other) override {
    const auto* edit = static_cast<const GestureCommand*>(other);
    if (edit->gesture_ != gesture_ || edit->key_ != key_) return false;
    after_ = edit->after_;
    setObsolete(same(before_, after_));
    return true;
  }

 protected:
  virtual void apply(AvatarDocument& document, const Value& value) = 0;
  // Values without == (a landmark) say what "the same" means for them.
  virtual bool same(const Value& a, const Value& b) const {
    if constexpr (std::equality_comparable<Value>) return a == b;
    else return false;
  }

 private:
  AvatarDocument* document_;
  std::string key_;
  Value before_, after_;
  int gesture_;
};

}  // namespace avatara::editor

// Errors a user can cause (a bad file, a bad argument) travel as values, not exceptions.
// An Error carries one line a person can act on: where (file, line, element) and what was
// expected. Result<T> is either a value or such an error.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace avatara {

struct Error {
  std::string message;
};

// "file:line: what" when a line is known, "file: what" otherwise.
Error errorAt(const std::string& file, int line, const std::string& what);
Error errorAt(const std::string& file, const std::string& what);

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}
  Result(Error error) : state_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<T>(state_); }
  const T& value() const& { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const { return std::get<Error>(state_); }

 private:
  std::variant<T, Error> state_;
};

// For operations that produce nothing but may fail.
struct Done {};
using Status = Result<Done>;
inline Status success() { return Done{}; }

}  // namespace avatara

// Early returns that keep readers of user files linear: evaluate a Result, hand its error to the
// caller, or bind its value.
#define AVATARA_TRY(var, expr)                      \
  auto var##_result = (expr);                       \
  if (!var##_result) return var##_result.error();   \
  auto var = std::move(var##_result).value()

#define AVATARA_CHECK(expr)                 \
  do {                                      \
    auto avatara_status_ = (expr);          \
    if (!avatara_status_) return avatara_status_.error(); \
  } while (0)

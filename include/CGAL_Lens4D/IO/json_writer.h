// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A minimal JSON writer for reports (distortion statistics, timings, parameters): values are
// appended to a std::string with correct commas, escaped strings, `null` for non-finite numbers
// (JSON has no NaN or infinity) and, by default, two-space indentation. Header-only.

#ifndef CGAL_LENS4D_IO_JSON_WRITER_H
#define CGAL_LENS4D_IO_JSON_WRITER_H

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/internal/atomic_file.h>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

/// \file
/// \ingroup PkgLens4DIO
/// \brief A minimal JSON writer for reports (distortion statistics, timings, parameters): values
/// are appended to a std::string with correct commas, escaped strings, `null` for non-finite
/// numbers (JSON has no NaN or infinity) and, by default, two-space indentation.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DIO
/// @{

/// Builds one JSON document (an object, an array or a single value) into a string.
///
/// \code
///   Json_writer w;
///   w.begin_object();
///   w.key("cells").value(std::size_t(1572864));
///   w.key("max_distortion").value(2.5);
///   w.key("radii").begin_array().value(0.1).value(0.2).end_array();
///   w.end_object();
///   write_text_file_atomically("report.json", w.str() + "\n");
/// \endcode
/// gives
/// \code
///   {
///     "cells": 1572864,
///     "max_distortion": 2.5,
///     "radii": [
///       0.1,
///       0.2
///     ]
///   }
/// \endcode
/// Empty containers are written `{}` and `[]`. Doubles are written in the shortest form that
/// reads back to the same value ("0.1", "1e+300", "-0"); NaN and infinities as `null`.
/// Strings are expected in UTF-8 and copied byte for byte, except that `"`, `\` and the control
/// characters U+0000..U+001F are escaped (`\"`, `\\`, `\n`, `\t`, `\r`, `\b`, `\f`, `\u00XX`).
///
/// Every method that breaks the structure (a value in an object without a key, a key in an
/// array, `end_array()` closing an object, a second top-level value, ...) throws `Error`
/// (INVALID_PARAMETER) naming the mistake; the writer is then left unchanged.
class Json_writer {
public:
  /// `indent`: spaces per nesting level; 0 writes everything on one line without spaces.
  /// Throws `Error` (INVALID_PARAMETER) for a negative indent.
  explicit Json_writer(int indent = 2) : indent_(indent) {
    if (indent < 0)
      throw Error(Error_code::INVALID_PARAMETER,
                  "Json_writer: negative indentation " + std::to_string(indent));
  }

  /// Opens an object `{` (as a value: after `key()`, in an array, or at the top level).
  Json_writer& begin_object() {
    before_value("begin_object()");
    out_ += '{';
    stack_.push_back(Frame{true, 0});
    return *this;
  }

  /// Closes the innermost object. Throws INVALID_PARAMETER if it is an array, if no container is
  /// open, or if the last key has no value.
  Json_writer& end_object() { return end_container(true); }

  /// Opens an array `[` (as a value).
  Json_writer& begin_array() {
    before_value("begin_array()");
    out_ += '[';
    stack_.push_back(Frame{false, 0});
    return *this;
  }

  /// Closes the innermost array. Throws INVALID_PARAMETER if it is an object or none is open.
  Json_writer& end_array() { return end_container(false); }

  /// Writes the key of the next member of the innermost object (escaped like a string value).
  /// Throws INVALID_PARAMETER outside an object or when the previous key has no value yet.
  Json_writer& key(std::string_view name) {
    if (stack_.empty() || !stack_.back().is_object)
      misuse("key(\"" + std::string(name) + "\") outside an object");
    if (key_pending_) misuse("key(\"" + std::string(name) + "\") after a key without value");
    separate();
    append_string(name);
    out_ += indent_ > 0 ? ": " : ":";
    key_pending_ = true;
    return *this;
  }

  /// Writes a number; NaN and +-infinity are written as `null`.
  Json_writer& value(double x) {
    before_value("value()");
    if (!std::isfinite(x)) {
      out_ += "null";
    } else {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof(buf), x);
      out_.append(buf, r.ptr);
    }
    return *this;
  }

  /// Writes an integer exactly (int, long, std::size_t, std::int64_t, ...; not bool).
  template <
      class Integer,
      std::enable_if_t<std::is_integral_v<Integer> && !std::is_same_v<Integer, bool>, int> = 0>
  Json_writer& value(Integer x) {
    before_value("value()");
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof(buf), x);
    out_.append(buf, r.ptr);
    return *this;
  }

  /// Writes `true` or `false`.
  Json_writer& value(bool b) {
    before_value("value()");
    out_ += b ? "true" : "false";
    return *this;
  }

  /// Writes an escaped string (std::string converts to std::string_view).
  Json_writer& value(std::string_view s) {
    before_value("value()");
    append_string(s);
    return *this;
  }

  /// Writes an escaped string (without this overload a literal would become a bool).
  /// Throws INVALID_PARAMETER for a null pointer.
  Json_writer& value(const char* s) {
    if (s == nullptr) misuse("value() with a null const char*");
    return value(std::string_view(s));
  }

  /// Writes `null`.
  Json_writer& null_value() {
    before_value("null_value()");
    out_ += "null";
    return *this;
  }

  /// True when one complete top-level value has been written (every container closed).
  bool is_complete() const { return root_done_ && stack_.empty(); }

  /// The document (no trailing newline). Throws INVALID_PARAMETER while it is incomplete.
  const std::string& str() const {
    if (!is_complete())
      misuse(stack_.empty()
                 ? std::string("str() before any value")
                 : "str() with " + std::to_string(stack_.size()) + " unclosed container(s)");
    return out_;
  }

  /// The text written so far, complete or not (for diagnostics). Never throws.
  const std::string& partial_str() const noexcept { return out_; }

  /// Escapes `s` as the content of a JSON string (without the surrounding quotes).
  static std::string escape(std::string_view s) {
    std::string r;
    r.reserve(s.size());
    append_escaped(r, s);
    return r;
  }

private:
  struct Frame {
    bool is_object;
    std::size_t count; // members or elements written so far
  };

  [[noreturn]] static void misuse(const std::string& what) {
    throw Error(Error_code::INVALID_PARAMETER, "Json_writer: " + what);
  }

  void newline(std::size_t depth) {
    if (indent_ == 0) return;
    out_ += '\n';
    out_.append(depth * static_cast<std::size_t>(indent_), ' ');
  }

  // Comma (when needed) and line break before the next member or element.
  void separate() {
    Frame& f = stack_.back();
    if (f.count > 0) out_ += ',';
    newline(stack_.size());
    ++f.count;
  }

  void before_value(const char* what) {
    if (stack_.empty()) {
      if (root_done_) misuse(std::string(what) + " after the complete top-level value");
      root_done_ = true;
      return;
    }
    if (stack_.back().is_object) {
      if (!key_pending_) misuse(std::string(what) + " in an object without key()");
      key_pending_ = false;
      return;
    }
    separate();
  }

  Json_writer& end_container(bool object) {
    const char* name = object ? "end_object()" : "end_array()";
    if (stack_.empty()) misuse(std::string(name) + " without an open container");
    if (stack_.back().is_object != object)
      misuse(std::string(name) + " closing " + (object ? "an array" : "an object"));
    if (key_pending_) misuse(std::string(name) + " after a key without value");
    const bool empty = stack_.back().count == 0;
    stack_.pop_back();
    if (!empty) newline(stack_.size());
    out_ += object ? '}' : ']';
    return *this;
  }

  void append_string(std::string_view s) {
    out_ += '"';
    append_escaped(out_, s);
    out_ += '"';
  }

  static void append_escaped(std::string& r, std::string_view s) {
    static const char hex[] = "0123456789abcdef";
    for (const char ch : s) {
      const unsigned char c = static_cast<unsigned char>(ch);
      switch (c) {
      case '"':
        r += "\\\"";
        break;
      case '\\':
        r += "\\\\";
        break;
      case '\n':
        r += "\\n";
        break;
      case '\t':
        r += "\\t";
        break;
      case '\r':
        r += "\\r";
        break;
      case '\b':
        r += "\\b";
        break;
      case '\f':
        r += "\\f";
        break;
      default:
        if (c < 0x20) {
          r += "\\u00";
          r += hex[c >> 4];
          r += hex[c & 15];
        } else {
          r += ch;
        }
      }
    }
  }

  std::string out_;
  std::vector<Frame> stack_;
  int indent_;
  bool key_pending_ = false;
  bool root_done_ = false;
};

/// Writes `text` to `path` byte for byte, atomically: the file appears complete or not at all,
/// and an existing file keeps its content when writing fails.
/// Throws `Error` (IO_ERROR, naming `path`) when the directory does not exist, the file cannot
/// be created or a write fails.
inline void write_text_file_atomically(const std::string& path, const std::string& text) {
  internal::Atomic_output_file file(path);
  file.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  file.commit();
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_IO_JSON_WRITER_H

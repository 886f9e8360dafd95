#pragma once
// A strict little JSON reader for the replay tests (RFC 8259: objects, arrays, strings with
// escapes, numbers, true/false/null; nothing else, no trailing text). It is here so the tests
// can parse the .glb's JSON chunk without a library; a syntax error throws std::runtime_error
// with the byte offset.
#include <cctype>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace minijson {

struct Value {
  enum Kind { Null, Bool, Number, String, Array, Object } kind = Null;
  bool b = false;
  double n = 0;
  std::string s;
  std::vector<Value> a;
  std::map<std::string, Value> o;
  const Value& operator[](const std::string& k) const {
    const auto it = o.find(k);
    if (kind != Object || it == o.end()) throw std::runtime_error("no member '" + k + "'");
    return it->second;
  }
  const Value& operator[](std::size_t i) const {
    if (kind != Array || i >= a.size()) throw std::runtime_error("no element " + std::to_string(i));
    return a[i];
  }
  bool has(const std::string& k) const { return kind == Object && o.count(k); }
};

class Parser {
public:
  explicit Parser(const std::string& t) : t_(t) {}
  Value document() {
    Value v = value();
    ws();
    if (i_ != t_.size()) fail("text after the value");
    return v;
  }

private:
  [[noreturn]] void fail(const std::string& what) { throw std::runtime_error("JSON: " + what + " at byte " + std::to_string(i_)); }
  void ws() { while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\r' || t_[i_] == '\t')) ++i_; }
  char peek() { ws(); if (i_ >= t_.size()) fail("unexpected end"); return t_[i_]; }
  void expect(char c) { if (peek() != c) fail(std::string("expected '") + c + "'"); ++i_; }
  bool word(const char* w) {
    const std::string s(w);
    if (t_.compare(i_, s.size(), s) == 0) { i_ += s.size(); return true; }
    return false;
  }
  std::string string() {
    expect('"');
    std::string s;
    while (true) {
      if (i_ >= t_.size()) fail("unterminated string");
      const char c = t_[i_++];
      if (c == '"') return s;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') { s += c; continue; }
      if (i_ >= t_.size()) fail("unterminated escape");
      const char e = t_[i_++];
      if (e == 'u') {
        if (i_ + 4 > t_.size()) fail("short \\u escape");
        for (int k = 0; k < 4; ++k) if (!std::isxdigit(static_cast<unsigned char>(t_[i_ + k]))) fail("bad \\u escape");
        s += '?';  // the tests compare ASCII names only
        i_ += 4;
      } else if (std::string("\"\\/bfnrt").find(e) != std::string::npos) {
        s += e;
      } else {
        fail("bad escape");
      }
    }
  }
  Value value() {
    Value v;
    const char c = peek();
    if (c == '{') {
      v.kind = Value::Object;
      ++i_;
      if (peek() == '}') { ++i_; return v; }
      while (true) {
        const std::string k = string();
        if (v.o.count(k)) fail("member '" + k + "' given twice");
        expect(':');
        v.o[k] = value();
        if (peek() == ',') { ++i_; continue; }
        expect('}');
        return v;
      }
    }
    if (c == '[') {
      v.kind = Value::Array;
      ++i_;
      if (peek() == ']') { ++i_; return v; }
      while (true) {
        v.a.push_back(value());
        if (peek() == ',') { ++i_; continue; }
        expect(']');
        return v;
      }
    }
    if (c == '"') { v.kind = Value::String; v.s = string(); return v; }
    if (word("true")) { v.kind = Value::Bool; v.b = true; return v; }
    if (word("false")) { v.kind = Value::Bool; return v; }
    if (word("null")) return v;
    // number: -?(0|[1-9]\d*)(\.\d+)?([eE][+-]?\d+)?
    const std::size_t start = i_;
    if (t_[i_] == '-') ++i_;
    auto digits = [&] { const std::size_t s0 = i_; while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_; return i_ > s0; };
    if (i_ < t_.size() && t_[i_] == '0') ++i_; else if (!digits()) fail("bad value");
    if (i_ < t_.size() && t_[i_] == '.') { ++i_; if (!digits()) fail("bad fraction"); }
    if (i_ < t_.size() && (t_[i_] == 'e' || t_[i_] == 'E')) {
      ++i_;
      if (i_ < t_.size() && (t_[i_] == '+' || t_[i_] == '-')) ++i_;
      if (!digits()) fail("bad exponent");
    }
    v.kind = Value::Number;
    v.n = std::strtod(t_.substr(start, i_ - start).c_str(), nullptr);
    return v;
  }
  const std::string& t_;
  std::size_t i_ = 0;
};

inline Value parse(const std::string& text) { return Parser(text).document(); }

}  // namespace minijson

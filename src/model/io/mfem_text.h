// Text layer of the MFEM readers: '#'-comment-free tokens with line numbers for
// errors, knot vectors and FiniteElementSpace blocks.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "model/error.h"

namespace igacast::mfem {

class Tokens {
 public:
  // hasHeader: the first line is the format's header (a mesh), not tokens (a GridFunction).
  Tokens(const std::string& text, const std::string& file, bool hasHeader = true) : file_(file) {
    std::istringstream in(text);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (n == 1 && hasHeader) {
        header_ = line;
        continue;
      }
      const size_t hash = line.find('#');
      if (hash != std::string::npos) line.resize(hash);
      std::istringstream ls(line);
      std::string tok;
      while (ls >> tok) t_.push_back(tok), line_.push_back(n);
    }
  }
  const std::string& header() const { return header_; }
  bool done() const { return p_ >= t_.size(); }
  size_t left() const { return t_.size() - p_; }  // tokens not read yet
  std::string peek() const { return done() ? std::string() : t_[p_]; }
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& field, const std::string& msg, int patch = -1) const {
    // "mesh:12: field: ..." (file:line, as compilers write it).
    throw ModelError(fmt::format("{}:{}", file_, line()), patch, field, msg);
  }
  std::string next(const std::string& field) {
    if (done()) fail(field, "unexpected end of file");
    return t_[p_++];
  }
  void expect(const std::string& word) {
    const std::string w = next(word);
    if (w != word) {
      --p_;
      fail(word, fmt::format("expected section '{}', found '{}'", word, w));
    }
  }
  // The line of the next token (of the last one at the end).
  int line() const { return done() ? (line_.empty() ? 1 : line_.back()) : line_[p_]; }
  long integer(const std::string& field) {
    const std::string w = next(field);
    char* end = nullptr;
    const long v = std::strtol(w.c_str(), &end, 10);
    if (end == w.c_str() || *end) {
      --p_;
      fail(field, fmt::format("'{}' is not an integer", w));
    }
    return v;
  }
  double real(const std::string& field) {
    const std::string w = next(field);
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end) {
      --p_;
      fail(field, fmt::format("'{}' is not a number", w));
    }
    if (!std::isfinite(v)) {  // MFEM writes no inf or nan: a broken file, named here
      --p_;
      fail(field, fmt::format("'{}' is not a finite number", w));
    }
    return v;
  }
  long count(const std::string& field, long max = 100000000) {
    const long n = integer(field);
    if (n < 0 || n > max) {
      --p_;
      fail(field, fmt::format("count {} is out of range", n));
    }
    return n;
  }

 private:
  std::string file_;
  std::string header_;
  std::vector<std::string> t_;
  std::vector<int> line_;
  size_t p_ = 0;
};

struct KnotVec {
  int degree = 0;
  std::vector<double> knots;
  int ncp() const { return static_cast<int>(knots.size()) - degree - 1; }
};

inline KnotVec readKnotVector(Tokens& tk, const std::string& field) {
  KnotVec kv;
  kv.degree = static_cast<int>(tk.count(field, 64));
  const long n = tk.count(field);
  if (n < std::max(2, kv.degree + 1))
    tk.fail(field, fmt::format("{} control points are too few for degree {}", n, kv.degree));
  for (long i = 0; i < n + kv.degree + 1; ++i) kv.knots.push_back(tk.real(field));
  return kv;
}

inline KnotVec flipped(const KnotVec& kv) {
  KnotVec f = kv;
  const double a = kv.knots.front(), b = kv.knots.back();
  const size_t n = kv.knots.size();
  for (size_t i = 0; i < n; ++i) f.knots[i] = a + b - kv.knots[n - 1 - i];
  return f;
}

// A FiniteElementSpace block and its values. A space other than the mesh's own
// NURBSExtension is what MFEM's FiniteElementSpace::Load makes of
//  - v0.9 "FiniteElementCollection: NURBS<k>" with k not the mesh's one order:
//    NURBSExtension(mesh, k), unit weights;
//  - v1.0 "NURBS_order k" or "NURBS_orders" (one per knot vector): the same with k or
//    per-knot-vector orders, then optionally "NURBS_weights" (one per dof of that space).
// The highest order a space's header may name: a bound for reading (an order above
// kMaxSupportedDegree is refused later, with that message), so that no order from a broken
// file sizes an allocation.
inline constexpr long kMaxFespaceOrder = 64;

struct FespaceBlock {
  std::string collection;
  int vdim = 1;
  int ordering = 0;
  bool v10 = false;
  int order = -1;               // NURBS_order, or the k of a v0.9 "NURBS<k>" (-1: none)
  std::vector<long> orders;     // NURBS_orders
  std::vector<double> weights;  // NURBS_weights
  int orderLine = 0, weightsLine = 0, valuesLine = 0;
  std::string orderField;  // "NURBS_order", "NURBS_orders" or "FiniteElementCollection"
  std::vector<double> values;
  // A v1.0 section of another space than the mesh's (NURBS_order(s), NURBS_weights).
  bool v10Space() const { return (v10 && !orderField.empty()) || !weights.empty(); }
};

// The two headers MFEM 4.x writes: "FiniteElementSpace" (v0.9, a fixed order:
// "NURBS2") and "MFEM FiniteElementSpace v1.0" (variable orders, "NURBS"; its sections end
// at "End: MFEM FiniteElementSpace v1.0").
inline bool atFespace(const Tokens& tk) {
  return tk.peek() == "FiniteElementSpace" || tk.peek() == "MFEM";
}

inline bool isNumber(const std::string& w) {
  char* end = nullptr;
  std::strtod(w.c_str(), &end);
  return !w.empty() && end != w.c_str() && !*end;
}

// Reads a space and its values. Periodic spaces (NURBS_periodic) are refused; the v1.0
// sections of another space are read for the caller to check (the count of orders and
// weights depends on the mesh).
inline FespaceBlock readFespace(Tokens& tk) {
  FespaceBlock b;
  b.v10 = tk.peek() == "MFEM";
  if (b.v10) {
    tk.next("FiniteElementSpace");
    tk.expect("FiniteElementSpace");
    const std::string v = tk.next("FiniteElementSpace");
    if (v != "v1.0") {
      tk.fail("FiniteElementSpace", fmt::format("version '{}' is not supported (v1.0 is)", v));
    }
  } else {
    tk.expect("FiniteElementSpace");
  }
  while (!tk.done()) {
    const std::string k = tk.peek();
    if (k == "FiniteElementCollection:") {
      tk.next(k);
      b.orderLine = tk.line();
      b.collection = tk.next(k);
    } else if (k == "VDim:") {
      tk.next(k), b.vdim = static_cast<int>(tk.count("VDim", 16));
    } else if (k == "Ordering:") {
      tk.next(k), b.ordering = static_cast<int>(tk.count("Ordering", 1));
    } else {
      break;
    }
  }
  if (!b.v10 && b.collection.rfind("NURBS", 0) == 0 && b.collection.size() > 5) {
    const std::string k = b.collection.substr(5);
    char* end = nullptr;
    const long o = std::strtol(k.c_str(), &end, 10);
    b.orderField = "FiniteElementCollection";
    if (end != k.c_str() && !*end && (o < 0 || o > kMaxFespaceOrder))
      throw ModelError(fmt::format("{}:{}", tk.file(), b.orderLine), -1, b.orderField,
                       fmt::format("order {} of '{}' is out of range", k, b.collection));
    if (end != k.c_str() && !*end) b.order = static_cast<int>(o);
  }
  while (b.v10) {
    const std::string k = tk.peek();
    if (k == "End:") {
      tk.next(k);
      tk.expect("MFEM");
      tk.expect("FiniteElementSpace");
      tk.expect("v1.0");
      break;
    }
    if (k == "NURBS_order" || k == "NURBS_orders") {
      if (!b.orderField.empty() && b.orderField != "FiniteElementCollection")
        tk.fail(k, "order redefinition (a second NURBS_order(s) section)");
      b.orderLine = tk.line();
      b.orderField = k;
      tk.next(k);
      if (k == "NURBS_order") {
        b.order = static_cast<int>(tk.count(k, kMaxFespaceOrder));
      } else {
        while (!tk.done() && isNumber(tk.peek())) b.orders.push_back(tk.count(k, kMaxFespaceOrder));
        if (b.orders.empty()) tk.fail(k, "no orders");
      }
      continue;
    }
    if (k == "NURBS_weights") {
      if (b.order < 0 && b.orders.empty())
        tk.fail(k, "NURBS_orders have to be specified before NURBS_weights (as MFEM requires)");
      b.weightsLine = tk.line();
      tk.next(k);
      while (!tk.done() && isNumber(tk.peek())) {
        const int line = tk.line();
        const double w = tk.real(k);
        if (!(w > 0))
          throw ModelError(fmt::format("{}:{}", tk.file(), line), -1, k,
                           fmt::format("weight {} of dof {} is not positive", w, b.weights.size()));
        b.weights.push_back(w);
      }
      continue;
    }
    if (k == "NURBS_periodic") tk.fail(k, "periodic NURBS spaces are not supported");
    tk.fail("FiniteElementSpace",
            fmt::format("expected 'End: MFEM FiniteElementSpace v1.0', found '{}'", k));
  }
  b.valuesLine = tk.line();
  while (!tk.done()) b.values.push_back(tk.real("FiniteElementSpace values"));
  return b;
}

inline double nodeValue(const FespaceBlock& b, int dof, int c, int ndof) {
  return b.ordering == 1 ? b.values[static_cast<size_t>(dof) * b.vdim + c]
                         : b.values[static_cast<size_t>(c) * ndof + dof];
}

}  // namespace igacast::mfem

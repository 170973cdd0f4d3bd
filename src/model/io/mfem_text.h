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
  std::string peek() const { return done() ? std::string() : t_[p_]; }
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

// Mesh::GetQuadOrientation(base, test).
struct FespaceBlock {
  std::string collection;
  int vdim = 1;
  int ordering = 0;
  std::vector<double> values;
};

// The two headers MFEM 4.x writes: "FiniteElementSpace" (v0.9, a fixed order:
// "NURBS2") and "MFEM FiniteElementSpace v1.0" (variable orders, "NURBS"; its sections end
// at "End: MFEM FiniteElementSpace v1.0").
inline bool atFespace(const Tokens& tk) {
  return tk.peek() == "FiniteElementSpace" || tk.peek() == "MFEM";
}

// Reads a space on the mesh's own NURBS extension and its values. The v1.0 sections that
// define another space (NURBS_order(s), NURBS_weights) or periodic boundaries are refused.
inline FespaceBlock readFespace(Tokens& tk) {
  const bool v10 = tk.peek() == "MFEM";
  if (v10) {
    tk.next("FiniteElementSpace");
    tk.expect("FiniteElementSpace");
    const std::string v = tk.next("FiniteElementSpace");
    if (v != "v1.0") {
      tk.fail("FiniteElementSpace", fmt::format("version '{}' is not supported (v1.0 is)", v));
    }
  } else {
    tk.expect("FiniteElementSpace");
  }
  FespaceBlock b;
  while (!tk.done()) {
    const std::string k = tk.peek();
    if (k == "FiniteElementCollection:")
      tk.next(k), b.collection = tk.next(k);
    else if (k == "VDim:")
      tk.next(k), b.vdim = static_cast<int>(tk.count("VDim", 16));
    else if (k == "Ordering:")
      tk.next(k), b.ordering = static_cast<int>(tk.count("Ordering", 1));
    else
      break;
  }
  while (v10) {
    const std::string k = tk.peek();
    if (k == "End:") {
      tk.next(k);
      tk.expect("MFEM");
      tk.expect("FiniteElementSpace");
      tk.expect("v1.0");
      break;
    }
    if (k == "NURBS_order" || k == "NURBS_orders" || k == "NURBS_weights")
      tk.fail(k,
              "a space of other orders or weights than the mesh's is not supported (only the "
              "mesh's own NURBS space)");
    if (k == "NURBS_periodic") tk.fail(k, "periodic NURBS spaces are not supported");
    tk.fail("FiniteElementSpace",
            fmt::format("expected 'End: MFEM FiniteElementSpace v1.0', found '{}'", k));
  }
  while (!tk.done()) b.values.push_back(tk.real("FiniteElementSpace values"));
  return b;
}

inline double nodeValue(const FespaceBlock& b, int dof, int c, int ndof) {
  return b.ordering == 1 ? b.values[static_cast<size_t>(dof) * b.vdim + c]
                         : b.values[static_cast<size_t>(c) * ndof + dof];
}

}  // namespace igacast::mfem

// The one registry of front ends: every name the renderer, the CLI help, the tests and
// the bench know comes from this table (accel/factory.cpp), in its order; the first
// entry is the default. A new front end is one line there.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "accel/accel.h"

namespace igacast {

struct FrontEndEntry {
  const char* name;                     // the --accel value
  std::unique_ptr<FrontEnd> (*make)();  // a fresh front end
  const char* help;                     // one line: what it is
  const char* reads;                    // the FrontEndOptions it reads, for help
  bool singlePass;                      // interleaves traversal and kernel (cast only)
  // What it intersects the rays with: "hulls" (the faces' convex hulls, whose crossings
  // give the same intervals whoever finds them) or "parallelepipeds".
  const char* proxies;
  // The slow, obviously right reference the others are checked against (cost pixels x
  // triangles): tests run it on small images, the bench on small sizes only.
  bool reference = false;
};

// Every front end, the default first.
const std::vector<FrontEndEntry>& frontEndRegistry();

// The entry of `name`, or nullptr.
const FrontEndEntry* findFrontEnd(const std::string& name);

// One line per front end: name, help, the options it reads (for `igacast render --help`
// or the README).
std::string frontEndDescriptions();

}  // namespace igacast

// The options every rendering command shares (DESIGN.md "The igacast command"):
// camera, what is shown, front end and kernel variants, precision, threads.
//
// The front-end and kernel options are one table (options.cpp: kOptionTable), one
// row per option: flag, stats-JSON key, help, type, range, and the field it sets.
// Their defaults are the initial values of the fields themselves (RenderSettings:
// FrontEndOptions and KernelOptions, kernel code), so the parser, the help text, the
// stats JSON and the kernel read one definition.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "kernel/options.h"
#include "render/renderer.h"

namespace igacast::setup {

// What the command line says about the view; empty / NaN: the scene's (or the
// automatic view's) own.
struct ViewOptions {
  std::string view;
  std::string eye, target, up;
  double fov = std::numeric_limits<double>::quiet_NaN();
  std::string size;  // WxH
  std::string attribute;
  std::vector<double> iso;
  std::string boundary;
  double boundaryOpacity = KernelOptions<double>().boundaryOpacity;
};

// What the command line says about the front end and the kernel: the renderer's own
// settings (whose defaults are the defaults) and the thread count.
struct KernelCliOptions {
  RenderSettings render;
  int threads = 0;  // 0: all cores
};

enum class OptionType { Int, PositiveReal, Flag, Choice };

// One front-end or kernel option. A Flag row's field is the positive bool that the
// flag (--no-...) turns off; a Choice row's value is the index of its name.
struct OptionRow {
  const char* flag;  // "--eps-px"
  const char* key;   // under "options" in the stats JSON; nullptr: not recorded
  const char* help;  // what it is; the default and the choices are appended
  OptionType type;
  double lo, hi;                          // Int: accepted range (inclusive)
  std::vector<std::string> (*choices)();  // Choice: the names, by value
  double (*get)(const KernelCliOptions&);
  void (*set)(KernelCliOptions&, double);
};

const std::vector<OptionRow>& optionTable();

// The help text of a row, with its default and choices.
std::string optionHelp(const OptionRow& row);

void addViewOptions(CLI::App* app, ViewOptions& v);
void addKernelOptions(CLI::App* app, KernelCliOptions& k);

// The table's options as the stats JSON records them ("options").
nlohmann::json kernelOptionsJson(const KernelCliOptions& k);

}  // namespace igacast::setup

// ulc_fault_campaign: every fault the virtual Pacifica can inject (and the node's clock jumps),
// at speed and at rest, against the ULC in closed loop; prints the verdict table and, with
// --markdown FILE, puts it between the <!-- faults:begin --> and <!-- faults:end --> markers of
// FILE (docs/reliability.md). Exit status: 0 every case passed, 1 a case failed, 2 bad input or an output that could not be written.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/common/checked_output.hpp"
#include "apps/ulc_fault_campaign/campaign.hpp"
#include "ulc/params/load.hpp"

namespace {

/// The program; main() turns what it throws into exit status 2.
int run(int argc, char** argv) {
  std::string params_dir = ULC_DEFAULT_PARAMS_DIR;
  std::vector<std::string> only;
  std::string markdown;
  bool list = false;
  CLI::App app{
      "Plays every fault the virtual Pacifica can inject, and the node's clock jumps, at 10 m/s\n"
      "and at rest against the ULC, and judges each from what the ULC sent and reported: the\n"
      "axis released within 100 ms + one cycle, the right reason and 0x078 flags, nothing the\n"
      "spec forbids sent, recovery as the spec says (docs/reliability.md). Exit status: 0 all\n"
      "passed, 1 a case failed, 2 bad input or an output that could not be written.",
      "ulc_fault_campaign"};
  app.add_option("--params", params_dir, "Parameter directory (pacifica.yaml, controller.yaml)")
      ->check(CLI::ExistingDirectory)
      ->capture_default_str();
  app.add_option("--only", only, "Run only these faults (names as in --list)")->delimiter(',');
  app.add_option("--markdown", markdown,
                 "Replace the section between <!-- faults:begin --> and <!-- faults:end --> of "
                 "this file with the table (docs/reliability.md)");
  app.add_flag("--list", list, "List the faults and exit");
  CLI11_PARSE(app, argc, argv);
  {
    namespace c = ulc::campaign;
    std::vector<c::FaultCase> cases = c::all_cases();
    if (list) {
      for (const c::FaultCase& f : cases) std::cout << f.name << "  " << f.description << "\n";
      const std::string err = ulc::apps::flush_stdout();
      if (!err.empty()) throw std::runtime_error(err);
      return 0;
    }
    for (const std::string& name : only) {
      bool found = false;
      for (const c::FaultCase& f : cases) found = found || f.name == name;
      if (!found) throw std::invalid_argument("no fault '" + name + "' (see --list)");
    }
    c::Setup setup;
    setup.vehicle = ulc::params::load_vehicle_file(params_dir + "/pacifica.yaml");
    setup.sim = ulc::params::load_sim_file(params_dir + "/pacifica.yaml");
    setup.controller = ulc::params::load_controller_file(params_dir + "/controller.yaml");
    std::vector<c::CaseResult> results;
    for (const c::FaultCase& f : cases) {
      if (!only.empty() && std::find(only.begin(), only.end(), f.name) == only.end()) continue;
      for (const bool at_speed : {true, false}) results.push_back(c::run_case(f, at_speed, setup));
    }
    const std::string table = c::markdown_table(results);
    std::cout << table;
    if (!markdown.empty()) ulc::apps::replace_marked_section(markdown, "faults", table, "fault table");
    const std::string err = ulc::apps::flush_stdout();
    if (!err.empty()) throw std::runtime_error(err);
    int status = 0;
    for (const c::CaseResult& r : results) {
      if (!r.pass()) {
        std::cerr << "ulc_fault_campaign: " << r.name << " " << (r.at_speed ? "at speed" : "at rest")
                  << " FAILS\n";
        status = 1;
      }
    }
    return status;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "ulc_fault_campaign: " << e.what() << "\n";
    return 2;
  }
}

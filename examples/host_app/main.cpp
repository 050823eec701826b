// host_app — a program that links colibri::colibri, builds a small fixed-pitch
// RPM-controlled quadrotor from blocks in C++ (quadrotor.hpp), trims it in hover
// and in forward flight, simulates a longitudinal doublet from the hover trim,
// linearizes about the hover trim (bare airframe and with the SAS), and prints
// the results: rotor speeds, attitudes, the response at a few instants and the
// eigenvalues of both linear models.
//
// With `--out DIR` it also writes the result files there: trim_hover.json,
// trim_forward.json, time_history.csv (the doublet response, sampled at
// 100 Hz), linear_model.json (SAS on) and linear_model_bare.json;
// scripts/plot_results.py turns them into PNG figures.
//
//   usage: host_app [--out DIR]
//
// The command line is CLI11's: --help lists the options, a bad command line
// exits 2 with CLI11's message.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "colibri/colibri.hpp"
#include "quadrotor.hpp"

namespace {

void PrintTrim(const char* title, const colibri::Aircraft& ac, const colibri::TrimResult& t) {
  std::printf("%s: %s\n", title, t.message.c_str());
  for (int k = 1; k <= 4; ++k) {
    const std::string r = "rotor" + std::to_string(k);
    std::printf("  %s  omega = %8.3f rad/s  thrust = %7.4f N  torque = %8.5f N m\n", r.c_str(),
                t.op.x[ac.StateIndex(r + ".omega")], t.op.x[ac.StateIndex(r + ".thrust")],
                t.op.x[ac.StateIndex(r + ".torque")]);
  }
  std::printf("  phi = %.5f rad  theta = %.5f rad  psi = %.5f rad\n",
              t.op.x[ac.StateIndex("body.phi")], t.op.x[ac.StateIndex("body.theta")],
              t.op.x[ac.StateIndex("body.psi")]);
  std::printf("  inputs: lat %.5f  lon %.5f  col %.5f  ped %.5f\n", t.op.u[0], t.op.u[1],
              t.op.u[2], t.op.u[3]);
}

void PrintModes(const char* title, const colibri::LinearModel& lm) {
  std::printf("%s (%zu states):\n", title, lm.states.size());
  for (const auto& m : lm.modes) {
    std::printf("  %12.5f %+12.5fi  freq %9.4f rad/s  damping %8.4f  ", m.eigenvalue.real(),
                m.eigenvalue.imag(), m.frequency, m.damping);
    for (const auto& s : m.dominant_states) std::printf(" %s", s.c_str());
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  CLI::App app{"A program that builds a small quadrotor in C++ with colibri, trims it in hover and\n"
               "at 5 m/s, simulates a longitudinal doublet, linearizes it in hover and prints the\n"
               "results.",
               "host_app"};
  app.add_option("--out", out,
                 "also write the result files to DIR (created if missing): trim_hover.json, "
                 "trim_forward.json, time_history.csv, linear_model.json, "
                 "linear_model_bare.json")
      ->option_text("DIR");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help: printed to stdout, status 0
  } catch (const CLI::ParseError& e) {
    (void)app.exit(e);  // CLI11's message on stderr
    return 2;
  }
  try {
    if (!out.empty()) std::filesystem::create_directories(out);
    auto ac = quadrotor::Build();

    colibri::TrimSpec hover;
    const colibri::TrimResult h = colibri::Trim(*ac, hover);
    PrintTrim("hover trim", *ac, h);

    colibri::TrimSpec cruise;
    cruise.condition.airspeed = 5.0;  // m/s, level, heading north
    const colibri::TrimResult f = colibri::Trim(*ac, cruise, &h.op);
    PrintTrim("forward-flight trim at 5 m/s", *ac, f);

    colibri::SimulationOptions so;
    so.duration = 4.0;
    so.output_interval = out.empty() ? 0.5 : 0.01;
    so.outputs = {"rotor1.power", "rotor3.power", "body.airspeed", "body.climb_rate"};
    const colibri::InputSignal doublet = colibri::InputSignal::Parse("lon:doublet:0.05:1:0.5");
    const colibri::TimeHistory th = colibri::Simulate(*ac, h.op, {doublet}, so);
    std::printf("longitudinal doublet from hover (SAS on):\n");
    const Eigen::VectorXd theta = th.Series("body.theta"), q = th.Series("body.q"),
                          u = th.Series("body.u");
    for (size_t k = 0; k < th.time.size(); k += out.empty() ? 1 : 50)
      std::printf("  t = %4.1f s  theta = %+9.5f rad  q = %+9.5f rad/s  u = %+9.5f m/s\n",
                  th.time[k], theta[static_cast<long>(k)], q[static_cast<long>(k)],
                  u[static_cast<long>(k)]);
    std::printf("  %ld steps, %ld residual and %ld Jacobian evaluations, %.3f s wall\n",
                th.stats.steps, th.stats.residual_evaluations, th.stats.jacobian_evaluations,
                th.stats.wall_seconds);

    colibri::LinearizeOptions bare;
    bare.bare_airframe = true;
    bare.outputs = {"body.climb_rate", "rotor1.thrust"};
    colibri::LinearizeOptions sas = bare;
    sas.bare_airframe = false;
    const colibri::LinearModel lm_bare = colibri::Linearize(*ac, h.op, bare);
    const colibri::LinearModel lm_sas = colibri::Linearize(*ac, h.op, sas);
    PrintModes("hover linear model, bare airframe", lm_bare);
    PrintModes("hover linear model, SAS on", lm_sas);
    if (!out.empty()) {
      const std::filesystem::path dir(out);
      colibri::WriteTrimJson(*ac, h, (dir / "trim_hover.json").string());
      colibri::WriteTrimJson(*ac, f, (dir / "trim_forward.json").string());
      th.WriteCsv((dir / "time_history.csv").string());
      colibri::WriteLinearModelJson(*ac, lm_sas, (dir / "linear_model.json").string());
      colibri::WriteLinearModelJson(*ac, lm_bare, (dir / "linear_model_bare.json").string());
      std::printf("results written to %s\n", out.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "host_app: %s\n", e.what());
    return 1;
  }
}

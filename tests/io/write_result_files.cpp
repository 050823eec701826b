// Writes the result files that tests/io/check_mat_files.py reads with
// independent readers (scipy.io.loadmat, h5py), and references to compare
// them with that do not go through the MAT writers:
//
//   linear_model.json          the linear model (its own JSON, 17 digits)
//   linear_model.mat           version 5 (WriteLinearModelMat)
//   time_history.csv           TimeHistory::WriteCsv (17 digits)
//   time_history.mat           version 5 (WriteTimeHistoryMat)
//   time_history_stream.mat    version 7.3 (MatHistoryStream, blocks of 4 rows,
//                              fed sample by sample as the simulator would)
//   time_history_reference.json  every sample, names and units, written here
//                              with nlohmann-json
//
// usage: io_write_result_files OUT_DIR AIRCRAFT.urdf

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "colibri/colibri.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s OUT_DIR AIRCRAFT.urdf\n", argv[0]);
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    auto path = [&](const char* name) { return (dir / name).string(); };
    auto ac = colibri::LoadAircraft(argv[2]);
    const colibri::TrimResult trim = colibri::Trim(*ac, colibri::TrimSpec{});

    colibri::LinearizeOptions lo;
    lo.outputs = {"body.climb_rate", "rotor1.thrust"};
    const colibri::LinearModel lm = colibri::Linearize(*ac, trim.op, lo);
    colibri::WriteLinearModelJson(*ac, lm, path("linear_model.json"));
    colibri::WriteLinearModelMat(lm, path("linear_model.mat"));

    colibri::SimulationOptions so;
    so.duration = 0.5;
    so.output_interval = 0.05;  // 11 samples: blocks of 4 leave a partial one
    so.outputs = {"body.airspeed", "rotor1.rpm"};
    const colibri::TimeHistory th =
        colibri::Simulate(*ac, trim.op, {colibri::InputSignal::Parse("lon:doublet:0.05:0.1:0.2")}, so);
    th.WriteCsv(path("time_history.csv"));
    colibri::WriteTimeHistoryMat(th, path("time_history.mat"));

    colibri::MatHistoryStream stream(path("time_history_stream.mat"), 4);
    colibri::TimeHistory header = th;
    header.time.clear();
    stream.Begin(header);
    for (long k = 0; k < static_cast<long>(th.time.size()); ++k)
      stream.Sample(th.time[static_cast<size_t>(k)], th.x.row(k).transpose(),
                    th.xdot.row(k).transpose(), th.u.row(k).transpose(), th.y.row(k).transpose());
    stream.End(th.stats);

    nlohmann::json ref;
    ref["states"] = th.state_names;
    ref["inputs"] = th.input_names;
    ref["outputs"] = th.output_names;
    ref["state_units"] = th.state_units;
    ref["input_units"] = th.input_units;
    ref["output_units"] = th.output_units;
    ref["time"] = th.time;
    auto rows = [](const Eigen::MatrixXd& m) {
      nlohmann::json a = nlohmann::json::array();
      for (long r = 0; r < m.rows(); ++r) {
        nlohmann::json row = nlohmann::json::array();
        for (long c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
        a.push_back(row);
      }
      return a;
    };
    ref["x"] = rows(th.x);
    ref["xdot"] = rows(th.xdot);
    ref["u"] = rows(th.u);
    ref["y"] = rows(th.y);
    ref["colibri_version"] = colibri::kVersion;
    std::ofstream(path("time_history_reference.json")) << ref.dump(1) << '\n';
    std::printf("wrote the result files to %s\n", dir.string().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "io_write_result_files: %s\n", e.what());
    return 1;
  }
}

// benchsuite.cpp: `pl_benchsuite`, the benchmark suite's measuring half (scripts/bench/run_all.sh
// runs it and draws the charts). Opens one headless GLES context and runs the parts asked for:
//   pl_benchsuite [accuracy|stability|precision|frame|all]... --out DIR [--quick]
//                 [--content DIR] [--truth DIR]
// Writes accuracy.csv, stability.csv, precision.csv and frame.csv into DIR. Exit 0 ok,
// 1 a failure (one line naming it), 2 usage.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include "bench_common.h"
#include "display/display.h"

int main(int argc, char** argv) {
    pl::bench::SuiteOptions o;
    o.content_dir = PANOLIGHT_CONTENT_DIR;
    o.truth_dir = PANOLIGHT_TRUTH_DIR;
    std::vector<std::string> parts;
    CLI::App app{"panolight benchmark suite: accuracy, stability, precision and frame cost, as CSV"};
    app.add_option("parts", parts, "accuracy, stability, precision, frame or all (default all)");
    app.add_option("--out", o.out_dir, "Folder for the CSV files")->required();
    app.add_flag("--quick", o.quick, "A reduced set (CI: checks the files, not the timings)");
    app.add_option("--content", o.content_dir, "The bundled content folder");
    app.add_option("--truth", o.truth_dir, "The POV-Ray truth cases folder");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    if (parts.empty() || (parts.size() == 1 && parts[0] == "all")) parts = {"accuracy", "stability", "precision", "frame"};
    for (const std::string& p : parts)
        if (p != "accuracy" && p != "stability" && p != "precision" && p != "frame") {
            std::fprintf(stderr, "pl_benchsuite: unknown part '%s' (accuracy, stability, precision, frame, all)\n",
                         p.c_str());
            return 2;
        }
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    if (ec) {
        std::fprintf(stderr, "pl_benchsuite: %s: %s\n", o.out_dir.c_str(), ec.message().c_str());
        return 1;
    }
    pl::DisplayOptions d;
    d.backend = "headless";
    d.width = 16;
    d.height = 16;
    std::string error;
    std::unique_ptr<pl::Display> display = pl::open_display(d, &error);
    if (!display) {
        std::fprintf(stderr, "pl_benchsuite: %s\n", error.c_str());
        return 1;
    }
    for (const std::string& p : parts) {
        bool ok = false;
        if (p == "accuracy") ok = pl::bench::run_accuracy(o, &error);
        if (p == "stability") ok = pl::bench::run_stability(o, &error);
        if (p == "precision") ok = pl::bench::run_precision(o, &error);
        if (p == "frame") ok = pl::bench::run_frame(o, &error);
        if (!ok) {
            std::fprintf(stderr, "pl_benchsuite: %s: %s\n", p.c_str(), error.c_str());
            return 1;
        }
    }
    return 0;
}

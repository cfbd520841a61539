#pragma once
/// @file
/// What the `hevsim` command line does besides parsing its arguments, kept
/// apart so that other front ends (the Python binding, the examples' reports)
/// do the same. This header includes them all:
///
/// - <hevsim/io/grid.hpp>: `--set` grids over a vehicle file and the dotted-path setter;
/// - <hevsim/io/data_paths.hpp>: cycles and vehicles by file or name under data/,
///   `trace_file_name`, and (from <hevsim/vehicle/vehicle_json.hpp>) `read_vehicle_json`;
/// - <hevsim/vehicle/run_verdict.hpp>: `cycle_figures_of`, `limit_failures` (the
///   definition exit code 1 uses), `limits_hit`;
/// - <hevsim/vehicle/run_records.hpp>: `run_record` (the examples' `--json`
///   record), `figures_record`, the sweep CSV (`csv_*`), `terminal_progress`.
#include <hevsim/io/data_paths.hpp>
#include <hevsim/io/grid.hpp>
#include <hevsim/vehicle/run_records.hpp>
#include <hevsim/vehicle/run_verdict.hpp>
#include <hevsim/vehicle/vehicle_json.hpp>

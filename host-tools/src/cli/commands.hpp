// The suitkf subcommands. Each returns the process exit code: 0 success, 1 runtime failure,
// 2 bad usage or malformed input (one line on stderr says which).
#pragma once

namespace suitkf::cli {

int run_edit(int argc, char** argv);
int run_bench(int argc, char** argv);
int run_figures(int argc, char** argv);
int run_export(int argc, char** argv);
int run_inspect(int argc, char** argv);
int run_log(int argc, char** argv);
int run_view(int argc, char** argv);

}  // namespace suitkf::cli

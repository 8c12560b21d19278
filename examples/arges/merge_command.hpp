// examples/arges/merge_command.hpp: `arges merge`, database files (shards) joined into one
// (docs/tool.md).
#pragma once

#include "retrieval_common.hpp"

namespace arges::cli {

inline constexpr const char* merge_usage = "arges merge DB... -o DB";

inline constexpr const char* merge_help =
    "usage: arges merge DB... -o DB\n"
    "\n"
    "Joins database files built with the same attributes (the shards of arges index --shard)\n"
    "into one, in the order of the labels file. An object in two inputs must have the same\n"
    "class and graph (and mesh file, where both recorded it). The output may be one of the\n"
    "inputs (all are read before it is written), the way to grow a database by a shard;\n"
    "any other existing file there must be an arges database.\n";

/// `arges merge`: joins database files (the shards of `arges index --shard`) into one.
inline int run_merge(int argc, char** argv) {
  const auto help = [] { return std::string(merge_help) + exit_status_help(); };
  return run_command("merge", merge_usage, argc, argv, help, [](arguments& args) {
    const std::optional<std::filesystem::path> output = path_option(args.last("-o"));
    std::vector<std::filesystem::path> inputs;
    for (const auto& a : args.positional()) inputs.emplace_back(a);
    if (inputs.empty()) throw detail::usage_error("no database to merge");
    if (!output) throw detail::usage_error("no output database (-o DB)");
    // One of the inputs may be the output (a database grown by its shards: all are read
    // first); any other file there must be a database.
    if (std::ranges::none_of(inputs, [&](const auto& f) { return cli::same_file(*output, f); }))
      detail::refuse_non_database("-o", *output);
    const database_header first = read_database_header(inputs.front());
    const std::filesystem::path& file = inputs.front();
    return detail::with_policies(file, first, [&]<class P, class S>(P policy, S segmentation) {
      std::vector<database<P, S>> parts;
      for (const auto& f : inputs) parts.push_back(load_database<P, S>(f, policy, segmentation));
      const database<P, S> merged = merge<P, S>(parts);
      save_database(merged, *output);
      std::cerr << output->string() << ": " << merged.size() << " objects, "
                << merged.skipped().size() << " skipped meshes, from " << inputs.size()
                << " databases\n";
      return 0;
    });
  });
}

}  // namespace arges::cli

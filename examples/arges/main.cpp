// arges: the command-line tool (docs/tool.md). A thin shell over the library: each command,
// one file each (*_command.hpp, namespace arges::cli), reads its arguments with the one reader
// cli::arguments (cli.hpp; the policies' options from their declarations,
// segmentation_choice.hpp, repair_choice.hpp), calls the library and prints; no algorithm
// lives here. Each `run_<command>(argc, argv)` gets the arguments after the command's name and
// opens with cli::run_command; its body reads the options, computes, then prints text or JSON,
// each a named step of its file.
#include <cstring>
#include <iostream>
#include <string_view>

#include "creature_command.hpp"
#include "eval_command.hpp"
#include "holes_command.hpp"
#include "index_command.hpp"
#include "match_command.hpp"
#include "merge_command.hpp"
#include "query_command.hpp"
#include "seg_eval_command.hpp"
#include "segment_command.hpp"

namespace {

struct command {
  std::string_view name;
  int (*run)(int argc, char** argv);
};

constexpr command commands[] = {
    {"segment", arges::cli::run_segment}, {"seg-eval", arges::cli::run_seg_eval},
    {"index", arges::cli::run_index},     {"merge", arges::cli::run_merge},
    {"query", arges::cli::run_query},     {"match", arges::cli::run_match},
    {"eval", arges::cli::run_eval},       {"creature", arges::cli::run_creature},
    {"holes", arges::cli::run_holes},
};

constexpr const char* help = R"(arges: retrieval of 3D articulated objects by their parts
(Agathos, Pratikakis, Papadakis, Perantonis, Azariadis, Sapidis 2009)

usage: arges COMMAND [ARGS] (arges COMMAND --help for each)

commands:
  segment MESH     segment a closed mesh into core and protrusions; pictures (--svg, --ply),
                   benchmark labels (--seg), --json
  seg-eval DIR     score the segmentation against the human segmentations of a folder laid
                   out like the Princeton Segmentation Benchmark (RI, HD, Rm, Rf, GCE, LCE, CD)
  index LABELS     segment every mesh of a labelled collection and store its attributed
                   relational graph in a database file (-o DB); resumable, shardable
  merge DB...      join database files (shards) into one
  query DB MESH    rank the database's objects by EMD to a mesh; a page of pictures (--html)
  match A B        why two objects match: the pairs of parts the EMD joins, a picture (--svg)
  eval DB          every object queries the others: NN, FT, ST, E, DCG per class and overall
                   (the paper's Table 1), precision-recall plot (--pr OUT.svg), a page
                   with the worst queries pictured (--html OUT.html)
  creature OUT     write a generated creature (a body with limbs) as a mesh file
  holes LABELS OUT a labelled collection with seeded holes cut into its meshes (repair tests)

Meshes are OFF, OBJ, PLY or STL files of single closed, oriented 2-manifolds. A file that is
not gets a message naming the file, the defect and where.

Exit status, of every command: 0 ok, 1 error in the input or the work (a file that cannot be
read or written, a bad mesh or database), 2 usage error (an unknown command or option, a
missing or bad value; printed with the command's usage line), 3 done, but some meshes skipped
(index, seg-eval), 130 stopped by Ctrl-C or SIGTERM (index: the meshes finished are saved, the
same command continues).
)";

}  // namespace

int main(int argc, char** argv) {
  using namespace arges;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    (argc < 2 ? std::cerr : std::cout) << help;
    return argc < 2 ? cli::exit_usage : cli::exit_ok;
  }
  // Each command reports its own errors and returns its exit status (cli::run_command).
  const std::string_view name = argv[1];
  for (const command& c : commands)
    if (c.name == name) return c.run(argc - 2, argv + 2);
  const std::string command(name);
  std::cerr << "arges: unknown command '" << command << "' (see arges --help)\n";
  return cli::exit_usage;
}

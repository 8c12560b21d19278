// examples/arges/index_command.hpp: `arges index`, a database file built or extended from the
// meshes of a labels file (docs/tool.md). Exit status 3: done, but some meshes were skipped (listed
// on stderr); 130: stopped by Ctrl-C, the work done saved.
#pragma once

#include "retrieval_common.hpp"

namespace arges::cli {

inline constexpr const char* index_usage =
    "arges index LABELS -o DB [--attributes mpeg7|crsp|profile|crsp+profile|crsp+profile+edges] "
    "[--attribute-options TEXT] [--method paper|merge_tree|sdf|whole] [--global-weight W] "
    "[segmentation options] [repair options] [--threads N] [--shard I/N] [--save-every N] "
    "[--strict]";

/// `arges index`: builds or extends a database file from the meshes of a labels file.
inline int run_index(int argc, char** argv) {
  static constexpr const char* help =
      "usage: arges index LABELS -o DB [--attributes A]\n"
      "                   [--attribute-options TEXT] [--method paper|merge_tree|sdf|whole]\n"
      "                   [--global-weight W] [segmentation options] [--threads N] [--shard I/N]\n"
      "                   [--save-every N] [--strict]\n"
      "\n"
      "Segments every mesh listed in LABELS, builds its attributed relational graph and stores\n"
      "it with its class in the database file DB.\n"
      "  LABELS            a TSV file (header \"path<TAB>class\", paths relative to its folder)\n"
      "                    or a Princeton Shape Benchmark .cla file\n"
      "  -o DB             the database file; when it exists, only the meshes it lacks are\n"
      "                    computed (a stopped run started again continues), and those whose\n"
      "                    class or mesh file (recorded by size and content hash) changed,\n"
      "                    which replace what DB held for them (listed on stderr); neither\n"
      "                    LABELS nor a mesh may be DB (exit status 2)\n"
      "  --attributes A    crsp+profile (default: CRSP and the profile, cgal/attributes/crsp_profile.hpp),\n"
      "                    mpeg7 or crsp (the paper's two), or profile (intrinsic: a part's\n"
      "                    area, length and area profile along the geodesic distance from its\n"
      "                    base, which do not change with pose; graph/geodesic_profile.hpp),\n"
      "                    or crsp+profile+edges (crsp+profile with MPEG-7's binary attributes\n"
      "                    of each core-part edge, cgal/attributes/crsp_profile_edges.hpp); an existing\n"
      "                    DB keeps its own\n"
      "  --attribute-options TEXT  the attribute policy's options as its parameters() write\n"
      "                    them, e.g. \"spheres=16 bandwidth=8\" (crsp) or \"profile_weight=0.5\"\n"
      "                    (crsp+profile); recorded in DB, absent keys keep their defaults\n"
      "  --method M        the parts: merge_tree (default: one part per persistent maximum\n"
      "                    of pf), paper (core and protrusions, the paper's section 3.1),\n"
      "                    sdf (CGAL's shape diameter function segmentation, GPL), or whole\n"
      "                    (no parts: one global descriptor per object, e.g. the global CRSP\n"
      "                    baseline with --attributes crsp); an existing DB keeps its own\n"
      "  --global-weight W the share of a global descriptor in the distance: each object also\n"
      "                    gets the attributes of its whole surface, and distances are\n"
      "                    d / mean(d) + W g / mean(g), d the parts' EMD, g the global\n"
      "                    distance, the means over DB's objects (retrieval/fusion.hpp); default\n"
      "                    0.2 with merge_tree parts (docs/experiments/fusion.md), 0 (the parts\n"
      "                    alone, as the paper) with paper and sdf; recorded in DB\n"
      "  segmentation options (below) are recorded in DB; resuming needs none of them again;\n"
      "                    those of another method than DB's (a new DB: --method) are refused\n"
      "                    (--min-area-fraction 0.01 with sdf: CGAL's slivers otherwise make some\n"
      "                    objects near every other)\n"
      "  --threads N       worker threads (default: all cores)\n"
      "  --shard I/N       index only the objects I, I+N, I+2N, ... (0 <= I < N) of LABELS, to\n"
      "                    split a large collection over N jobs; join them with arges merge\n"
      "  --save-every N    save DB after every N meshes (default 32)\n"
      "  --strict          skip meshes that are not valid closed manifolds instead of repairing\n"
      "                    them (repairs are reported on stderr)\n"
      "  repair options (below) or --strict are recorded in DB, as the segmentation options\n"
      "                    are; resuming needs none of them, others are refused; arges query\n"
      "                    repairs its mesh with DB's\n"
      "Ctrl-C (or SIGTERM) starts no more meshes: those finished are saved, exit status 130,\n"
      "and the same command continues.\n"
      "A mesh that cannot be read, validated or segmented, or that fails in any other way (out\n"
      "of memory), is reported with the reason and skipped; the others are indexed. A skipped\n"
      "mesh is tried again once its file changes. A progress bar is drawn on stderr when it is\n"
      "a terminal, a one-line summary is printed otherwise.\n";
  return cli::run_command("index", index_usage, [&] {
    cli::arguments args(argc, argv);
    if (cli::printed_help(args, std::string(help) + cli::segmentation_options_help() + '\n' +
                                    cli::repair_options_help() + '\n' +
                                    cli::exit_status_help(",\n3 done, but some meshes skipped "
                                                          "(listed on stderr), 130 stopped by "
                                                          "Ctrl-C (the work done saved)")))
      return cli::exit_ok;
    const cli::typed_options typed = cli::take_segmentation_options(args);
    bool repair_typed = false;
    const repair_options repair_opts = cli::repair_options_from(args, repair_typed);
    const auto output = args.last("-o"), attributes = args.last("--attributes"),
               attribute_options = args.last("--attribute-options"),
               method = args.last("--method");
    std::optional<double> global_weight;
    if (const auto v = args.last("--global-weight"))
      global_weight = cli::number<double>("--global-weight", *v, detail::fusion_weight_range());
    std::size_t threads = 0, shard = 0, shards = 1, save_every = 32;
    if (const auto v = args.last("--threads"))
      threads = cli::number<std::size_t>("--threads", *v, cli::thread_range);
    if (const auto v = args.last("--save-every")) save_every = detail::positive("--save-every", *v);
    const bool strict = args.flags("--strict");
    if (const auto v = args.last("--shard")) {
      const auto slash = v->find('/');
      if (slash == std::string::npos) throw detail::usage_error("--shard wants I/N, not " + *v);
      shards = detail::positive("--shard", v->substr(slash + 1));
      shard = cli::number<std::size_t>("--shard", v->substr(0, slash));
      if (shard >= shards) throw detail::usage_error("--shard I/N wants 0 <= I < N, not " + *v);
    }
    const auto pos = args.positional();
    if (pos.size() > 1) throw detail::usage_error("one labels file only (got " + pos[1] + ")");
    const std::optional<std::string> labels =
        pos.empty() ? std::nullopt : std::optional<std::string>(pos[0]);
    if (!labels) throw detail::usage_error("no labels file");
    if (!output) throw detail::usage_error("no output database (-o DB)");
    if (strict && repair_typed)
      throw detail::usage_error("--strict runs no repair: no repair option");
    const std::filesystem::path db_file = *output;
    const auto all = read_labels(*labels);
    cli::input_files inputs{{"the labels file", *labels}};
    for (const auto& m : all) inputs.push_back({"the mesh", m.path});
    cli::refuse_input_as_output("-o", db_file, inputs);
    const bool exists = std::filesystem::exists(db_file);
    database_header h;
    h.policy_name = attributes.value_or(std::string(detail::default_attributes));
    // A new DB's policy options: the defaults with those of --attribute-options set on them.
    h.policy_parameters =
        detail::with_policy_type(h.policy_name, [&]<class P>(std::type_identity<P>) {
          const std::string defaults = P{}.parameters();
          return exists ? defaults : detail::with_options<P>(defaults, attribute_options);
        });
    h.segmentation_name = method.value_or(std::string(cli::default_method));
    if (!exists) h.segmentation_parameters = cli::parameters_named(h.segmentation_name, typed);
    if (h.segmentation_name == whole_object::name && global_weight.value_or(0) > 0)
      throw detail::usage_error("--global-weight is for a method with parts, not whole");
    h.fusion_parameters =
        global_fusion{global_weight.value_or(detail::default_weight_of(h.segmentation_name))}
            .parameters();
    if (exists) {
      h = read_database_header(db_file);
      check_recorded_names(db_file, h);
      if (attributes && *attributes != h.policy_name)
        throw format_error(db_file.string() + ": built with the attributes " + h.policy_name +
                           ", not " + *attributes);
      if (attribute_options) {
        const std::string run = detail::with_policy_type(
            h.policy_name, [&]<class P>(std::type_identity<P>) {
              return detail::with_options<P>(h.policy_parameters, attribute_options);
            });
        if (const std::string d = detail::differences(h.policy_parameters, run); !d.empty())
          throw format_error(db_file.string() + ": built with the attribute options " + d +
                             " (--attribute-options " + *attribute_options + ")");
      }
      if (method && *method != h.segmentation_name)
        throw format_error(db_file.string() + ": built with the segmentation " +
                           h.segmentation_name + ", not " + *method);
      if (global_weight && *global_weight != detail::fusion_of(h).weight)
        throw format_error(db_file.string() + ": built with the global weight " +
                           shortest_text(detail::fusion_of(h).weight) + ", not " +
                           shortest_text(*global_weight) + " (--global-weight)");
      // Resuming needs no options again, so the run's are the file's with the typed ones set
      // on them; any that differs is an error, whether or not its value is the default.
      // An option of another method would be ignored: refused as the other options and
      // method that disagree with the file are, an error in the input (exit status 1).
      if (const auto f = cli::foreign_option({h.segmentation_name}, typed))
        throw format_error(db_file.string() + ": built with the segmentation " +
                           h.segmentation_name + ", which has no option " + f->first +
                           " (an option of " + f->second + ")");
      const std::string run =
          cli::parameters_named(h.segmentation_name, typed, h.segmentation_parameters);
      const std::string built = cli::parameters_named(h.segmentation_name, {}, h.segmentation_parameters);
      if (const std::string d = detail::differences(built, run); !d.empty())
        throw format_error(db_file.string() + ": built with the segmentation options " + d +
                           " (the command line: " + cli::command_line(typed) +
                           "); resuming needs none of them");
    } else {
      cli::refuse_foreign_options({h.segmentation_name}, method.has_value(), typed);  // exit 2
    }
    // The repair options are recorded like the segmentation's: a new DB takes the command
    // line's, resuming keeps the file's and refuses others.
    std::string repair_run = strict ? "strict" : repair_opts.parameters();
    if (exists) {
      if ((strict || repair_typed) && repair_run != h.repair_parameters)
        throw format_error(db_file.string() + ": built with the repair options " +
                           (h.repair_parameters.empty() ? "(none recorded)"
                                                        : h.repair_parameters) +
                           ", not " + repair_run + " (the command line); resuming needs none");
      repair_run = h.repair_parameters;
    }
    h.repair_parameters = repair_run;
    const bool run_strict = repair_run == "strict";
    const repair_options run_repair =
        run_strict ? repair_options{} : repair_options::from_parameters(repair_run);
    std::vector<labelled_mesh> items;
    std::vector<std::uint64_t> ordinals;
    for (std::size_t i = shard; i < all.size(); i += shards) {
      items.push_back(all[i]);
      ordinals.push_back(i);
    }
    const auto limit = detail::thread_limit(threads);
    return detail::with_policies(db_file, h, [&]<class P, class S>(P policy, S segmentation) {
      database<P, S> db = exists ? load_database<P, S>(db_file, policy, segmentation)
                                 : database<P, S>(policy, segmentation, detail::fusion_of(h));
      if (!exists) db.set_repair_parameters(h.repair_parameters);
      // Where pictures of the answers find the meshes (query --html); a file of an older arges
      // that recorded none learns it from the run that continues it.
      if (db.labels_file().empty()) db.set_labels_file(std::filesystem::absolute(*labels));
      detail::progress_bar bar("indexing");
      const auto start = std::chrono::steady_clock::now();
      const detail::interrupt_guard guard;  // Ctrl-C: the meshes finished are saved
      const build_report r = db.add_meshes(
          items,
          [&](const std::filesystem::path& p) {
            return detail::read_input(p, run_strict, run_repair);
          },
          {.save_every = save_every,
           .on_progress = [&](std::size_t d, std::size_t t) { bar.update(d, t); },
           .on_batch = [&] { save_database(db, db_file); },
           .stop = [] { return detail::interrupted.load(); }},
          ordinals);  // positions in the whole labels file, so that merged shards keep its order
      save_database(db, db_file);
      bar.finish();
      if (r.stopped) {
        std::cerr << db_file.string() << ": stopped; " << r.indexed << " indexed and "
                  << r.skipped.size() << " skipped in this run are saved (" << db.size()
                  << " objects); the same command continues\n";
        return cli::exit_interrupted;
      }
      const double elapsed = detail::seconds_since(start);
      for (const auto& c : r.changed)
        std::cerr << "computed again " << c.name << ": " << c.reason << '\n';
      for (const auto& s : r.skipped) std::cerr << "skipped " << s.name << ": " << s.reason << '\n';
      for (const auto& s : r.skipped_before)
        std::cerr << "skipped " << s.name << " (in an earlier run): " << s.reason << '\n';
      const std::size_t computed = r.indexed + r.skipped.size();
      std::cerr << db_file.string() << ": " << r.indexed << " indexed, " << r.skipped.size()
                << " skipped, " << r.already_present << " already present, " << r.changed.size()
                << " computed again (changed); " << db.size()
                << " objects (" << P::name << ", " << S::name;
      if (db.fusion().fuses())
        std::cerr << ", fused with the global distance at weight "
                  << shortest_text(db.fusion().weight);
      std::cerr << "); " << std::fixed
                << std::setprecision(1) << elapsed << " s";
      if (computed > 0)
        std::cerr << ", " << std::setprecision(3) << elapsed / static_cast<double>(computed)
                  << " s per mesh";
      std::cerr << '\n';
      return r.skipped.empty() && r.skipped_before.empty() ? cli::exit_ok : cli::exit_skipped;
    });
  });
}

}  // namespace arges::cli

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

inline constexpr const char* index_help =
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
    "                    (crsp+profile); recorded in DB, absent keys keep their defaults.\n"
    "                    crsp+profile's global descriptor ends with the whole surface's\n"
    "                    heat-kernel histogram, which sees the shape and not the pose:\n"
    "                    \"hks_weight=0\" leaves it out (the default before it, fused at\n"
    "                    --global-weight 0.2); \"part_hks_weight=5\" adds each part's mean\n"
    "                    heat-kernel signature (spectral/heat_kernel_signature.hpp)\n"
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

namespace detail {

// The command line of `arges index`, read and checked.
struct index_options {
  typed_options typed;  // the segmentation options
  bool repair_typed = false, strict = false;
  repair_options repair;
  std::optional<std::string> output, attributes, attribute_options, method;
  std::optional<double> global_weight;
  std::size_t threads = 0, shard = 0, shards = 1, save_every = 32;
  std::string labels;
};

inline index_options read_index_options(arguments& args) {
  index_options o;
  o.typed = take_segmentation_options(args);
  o.repair = repair_options_from(args, o.repair_typed);
  o.output = args.last("-o");
  o.attributes = args.last("--attributes");
  o.attribute_options = args.last("--attribute-options");
  o.method = args.last("--method");
  if (const auto v = args.last("--global-weight"))
    o.global_weight = number<double>("--global-weight", *v, fusion_weight_range());
  o.threads = thread_count(args.last("--threads"));
  if (const auto v = args.last("--save-every")) o.save_every = positive("--save-every", *v);
  o.strict = args.flags("--strict");
  if (const auto v = args.last("--shard")) {
    const auto slash = v->find('/');
    if (slash == std::string::npos) throw usage_error("--shard wants I/N, not " + *v);
    o.shards = positive("--shard", v->substr(slash + 1));
    o.shard = number<std::size_t>("--shard", v->substr(0, slash));
    if (o.shard >= o.shards) throw usage_error("--shard I/N wants 0 <= I < N, not " + *v);
  }
  const auto pos = args.positional();
  if (pos.size() > 1) throw usage_error("one labels file only (got " + pos[1] + ")");
  if (pos.empty()) throw usage_error("no labels file");
  if (!o.output) throw usage_error("no output database (-o DB)");
  refuse_repair_with_strict(o.strict, o.repair_typed);
  o.labels = pos[0];
  return o;
}

// The header of the existing database `db_file`, checked against the command line `o`:
// resuming needs no options again, so any that disagrees with the file is an error in the
// input (exit status 1), whether or not its value is the default.
inline database_header checked_header(const index_options& o, const std::filesystem::path& db_file) {
  const database_header h = read_database_header(db_file);
  const auto built_with = [&](const std::string& what) {
    return format_error(db_file.string() + ": built with the " + what);
  };
  check_recorded_names(db_file, h);
  if (o.attributes && *o.attributes != h.policy_name)
    throw built_with("attributes " + h.policy_name + ", not " + *o.attributes);
  if (o.attribute_options) {
    const std::string run = with_attributes_type(h.policy_name, [&]<class P>(std::type_identity<P>) {
      return with_options<P>(h.policy_parameters, o.attribute_options);
    });
    if (const std::string d = differences(h.policy_parameters, run); !d.empty())
      throw built_with("attribute options " + d + " (--attribute-options " +
                       *o.attribute_options + ")");
  }
  if (o.method && *o.method != h.segmentation_name)
    throw built_with("segmentation " + h.segmentation_name + ", not " + *o.method);
  if (o.global_weight && *o.global_weight != fusion_of(h).weight)
    throw built_with("global weight " + shortest_text(fusion_of(h).weight) + ", not " +
                     shortest_text(*o.global_weight) + " (--global-weight)");
  // An option of another method would be ignored: refused as the other options and method
  // that disagree with the file are.
  if (const auto f = foreign_option({h.segmentation_name}, o.typed))
    throw built_with("segmentation " + h.segmentation_name + ", which has no option " + f->first +
                     " (an option of " + f->second + ")");
  const std::string run = parameters_named(h.segmentation_name, o.typed, h.segmentation_parameters);
  const std::string built = parameters_named(h.segmentation_name, {}, h.segmentation_parameters);
  if (const std::string d = differences(built, run); !d.empty())
    throw built_with("segmentation options " + d + " (the command line: " +
                     command_line(o.typed) + "); resuming needs none of them");
  return h;
}

// The header of the run: a new database's from the command line `o`, or the existing
// `db_file`'s checked against it; with the repair options, recorded like the segmentation's
// (a new database takes the command line's, resuming keeps the file's and refuses others).
inline database_header index_header(const index_options& o, const std::filesystem::path& db_file,
                                    bool exists) {
  const std::string attributes = o.attributes.value_or(std::string(default_attributes));
  const std::string method = o.method.value_or(std::string(default_method));
  database_header h;
  if (exists)
    check_attributes_name(attributes);
  else
    h = policies_header(attributes, o.attribute_options, method, o.typed);
  if (method == whole_object::name && o.global_weight.value_or(0) > 0)
    throw usage_error("--global-weight is for a method with parts, not whole");
  if (exists) {
    h = checked_header(o, db_file);
  } else {
    h.fusion_parameters =
        global_fusion{o.global_weight.value_or(default_weight_of(method))}.parameters();
    refuse_foreign_options({method}, o.method.has_value(), o.typed);  // exit status 2
  }
  std::string repair_run = o.strict ? "strict" : o.repair.parameters();
  if (exists) {
    if ((o.strict || o.repair_typed) && repair_run != h.repair_parameters)
      throw format_error(db_file.string() + ": built with the repair options " +
                         (h.repair_parameters.empty() ? "(none recorded)" : h.repair_parameters) +
                         ", not " + repair_run + " (the command line); resuming needs none");
    repair_run = h.repair_parameters;
  }
  h.repair_parameters = repair_run;
  return h;
}

// What a run of `arges index` did, on stderr; its exit status.
template <class P, class S>
int report_index(const build_report& r, const database<P, S>& db,
                 const std::filesystem::path& db_file, double elapsed) {
  if (r.stopped) {
    std::cerr << db_file.string() << ": stopped; " << r.indexed << " indexed and "
              << r.skipped.size() << " skipped in this run are saved (" << db.size()
              << " objects); the same command continues\n";
    return exit_interrupted;
  }
  for (const auto& c : r.changed)
    std::cerr << "computed again " << c.name << ": " << c.reason << '\n';
  for (const auto& s : r.skipped) std::cerr << "skipped " << s.name << ": " << s.reason << '\n';
  for (const auto& s : r.skipped_before)
    std::cerr << "skipped " << s.name << " (in an earlier run): " << s.reason << '\n';
  const std::size_t computed = r.indexed + r.skipped.size();
  std::cerr << db_file.string() << ": " << r.indexed << " indexed, " << r.skipped.size()
            << " skipped, " << r.already_present << " already present, " << r.changed.size()
            << " computed again (changed); " << db.size() << " objects (" << P::name << ", "
            << S::name;
  if (db.fusion().fuses())
    std::cerr << ", fused with the global distance at weight " << shortest_text(db.fusion().weight);
  std::cerr << "); " << std::fixed << std::setprecision(1) << elapsed << " s";
  if (computed > 0)
    std::cerr << ", " << std::setprecision(3) << elapsed / static_cast<double>(computed)
              << " s per mesh";
  std::cerr << '\n';
  return r.skipped.empty() && r.skipped_before.empty() ? exit_ok : exit_skipped;
}

// Indexes the meshes of `all` that are the run's (its shard) into the database `db_file`,
// new or continued (`exists`), of header `h`; saved every `o.save_every` meshes and at the end.
template <class P, class S>
int index_meshes(P policy, S segmentation, const index_options& o, const database_header& h,
                 const std::filesystem::path& db_file, bool exists,
                 const std::vector<labelled_mesh>& all) {
  database<P, S> db = exists ? load_database<P, S>(db_file, policy, segmentation)
                             : database<P, S>(policy, segmentation, fusion_of(h));
  if (!exists) db.set_repair_parameters(h.repair_parameters);
  // Where pictures of the answers find the meshes (query --html); a file of an older arges
  // that recorded none learns it from the run that continues it.
  if (db.labels_file().empty()) db.set_labels_file(std::filesystem::absolute(o.labels));
  std::vector<labelled_mesh> items;
  std::vector<std::uint64_t> ordinals;
  for (std::size_t i = o.shard; i < all.size(); i += o.shards) {
    items.push_back(all[i]);
    ordinals.push_back(i);
  }
  const mesh_reading reading = mesh_reading::recorded(h.repair_parameters);
  progress_bar bar("indexing");
  const auto start = std::chrono::steady_clock::now();
  const interrupt_guard guard;  // Ctrl-C: the meshes finished are saved
  const build_report r = db.add_meshes(
      items,
      [&](const std::filesystem::path& p) {
        return read_input(p, reading.strict, reading.repair);
      },
      {.save_every = o.save_every,
       .on_progress = [&](std::size_t d, std::size_t t) { bar.update(d, t); },
       .on_batch = [&] { save_database(db, db_file); },
       .stop = [] { return interrupted.load(); }},
      ordinals);  // positions in the whole labels file, so that merged shards keep its order
  save_database(db, db_file);
  bar.finish();
  return report_index(r, db, db_file, seconds_since(start));
}

}  // namespace detail

/// `arges index`: builds or extends a database file from the meshes of a labels file.
inline int run_index(int argc, char** argv) {
  const auto help = [] {
    return std::string(index_help) + segmentation_options_help() + '\n' + repair_options_help() +
           '\n' +
           exit_status_help(",\n3 done, but some meshes skipped (listed on stderr), 130 stopped "
                            "by Ctrl-C (the work done saved)");
  };
  return run_command("index", index_usage, argc, argv, help, [](arguments& args) {
    const detail::index_options o = detail::read_index_options(args);
    const std::filesystem::path db_file = *o.output;
    const auto all = read_labels(o.labels);
    input_files inputs{{"the labels file", o.labels}};
    for (const auto& m : all) inputs.push_back({"the mesh", m.path});
    refuse_input_as_output("-o", db_file, inputs);
    const bool exists = std::filesystem::exists(db_file);
    const database_header h = detail::index_header(o, db_file, exists);
    const auto limit = detail::thread_limit(o.threads);
    return detail::with_policies(db_file, h, [&]<class P, class S>(P policy, S segmentation) {
      return detail::index_meshes(std::move(policy), std::move(segmentation), o, h, db_file,
                                  exists, all);
    });
  });
}

}  // namespace arges::cli

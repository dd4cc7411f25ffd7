#include "dataset_options.hpp"

#include <gpipm/command_line.hpp>
#include <gpipm/command_options.hpp>

#include "object_labels.hpp"

namespace gpipm::perception::dataset {

using gpipm::command_line::UsageError;

const char* const kUsage =
    "usage: gpipm learn dataset INPUT [INPUT ...] -o DESCRIPTORS.csv --codebook FILE\n"
    "                           (--label CAT [--largest] | --labels FILE.yaml | --interactive)\n"
    "                           [--params FILE] [--topic TOPIC] [--every N] [--group capture|instance|NAME]\n"
    "                           [--skip-bad] [--png-dir DIR]\n"
    "  The descriptor CSV of `gpipm sim dataset` (codes w0.., label, group) from real captures, for\n"
    "  `gpipm learn train/evaluate [--grouped]`. Each INPUT is a PCD file (one capture) or an MCAP recording (ours\n"
    "  or rosbag2's; one capture per sensor_msgs/msg/PointCloud2 message on --topic, default the only such topic,\n"
    "  or every Nth with --every). Every capture is segmented by the TableSegmenter and each object described by\n"
    "  the ObjectDescriber (their entries in --params, default the built-in parameters) with the --codebook.\n"
    "  Labels, one row per labelled object (objects without a label are skipped and counted):\n"
    "    --label CAT        every object of every capture (a turntable session); --largest: only the largest one\n"
    "    --labels FILE.yaml per input (a key is the file as given, its name, its stem, or STEM_K for message K of a\n"
    "                       recording): `KEY: CAT`; `KEY: {objects: {1: cup, 3: box}}` by number (from 1, as\n"
    "                       `gpipm segment` prints them); `KEY: {positions: [{at: [x, y, z], label: cup}],\n"
    "                       radius: 0.05}` the object whose centroid is nearest, within radius metres\n"
    "    --interactive      for each capture, a picture DIR/<capture>_segmentation.png (--png-dir, default the\n"
    "                       folder of -o) with the objects numbered, each object's centroid, size and points on\n"
    "                       stderr, and a category read per object from stdin (empty or s: skip, q: stop and write\n"
    "                       what is labelled)\n"
    "  --group: capture (default: the file's stem, or the recording's stem _K), instance (the input file: one object\n"
    "  per recording), or NAME for every row. A capture that cannot be read or has no table is an error naming it,\n"
    "  unless --skip-bad, which reports each one and goes on. Progress on stderr, one line per capture.\n";

namespace {

void check_options(const Options& o) {
  if (o.inputs.empty()) throw UsageError("no input given (PCD files or MCAP recordings)");
  if (o.output.empty()) throw UsageError("-o DESCRIPTORS.csv is needed");
  if (o.codebook.empty()) throw UsageError("--codebook FILE is needed (the one the model's training data used)");
  const int sources = !o.label.empty() + !o.labels_file.empty() + o.interactive;
  if (sources != 1) throw UsageError("give exactly one of --label CAT, --labels FILE.yaml, --interactive");
  if (o.largest && o.interactive) throw UsageError("--largest goes with --label or --labels, not --interactive");
  if (!o.label.empty())
    if (const std::string problem = label_problem(o.label); !problem.empty()) throw UsageError("--label: " + problem);
  if (o.group != "capture" && o.group != "instance")
    if (const std::string problem = label_problem(o.group); !problem.empty())
      throw UsageError("--group: " + problem + " (a group name is a CSV field too)");
}

}  // namespace

Options parse_options(const std::vector<std::string>& args) {
  Options o;
  CLI::App app;
  app.set_help_flag();
  app.add_option("-o,--output", o.output);
  app.add_option("--codebook", o.codebook);
  app.add_option("--params", o.params);
  app.add_option("--label", o.label);
  app.add_option("--labels", o.labels_file);
  app.add_flag("--interactive", o.interactive);
  app.add_flag("--largest", o.largest);
  app.add_option("--topic", o.capture.topic);
  app.add_option("--every", o.capture.every)->check(gpipm::command_line::whole_number(1));
  app.add_option("--group", o.group);
  app.add_flag("--skip-bad", o.skip_bad);
  app.add_option("--png-dir", o.picture_dir);
  app.add_option("inputs", o.inputs);
  gpipm::command_line::parse_options(app, args);
  check_options(o);
  return o;
}

}  // namespace gpipm::perception::dataset

// Golden bytes from an independent serializer: every standard message, with the values test_ros2_interop.cpp
// builds in C++, serialized by Foxglove's ROS 2 CDR writer with ROS 2 Jazzy's definitions from
// @foxglove/rosmsg-msgs-common. Writes DIR/<Name>.foxglove.cdr, compares each with DIR/<Name>.gpipm.cdr when it
// is there, and decodes gpipm's bytes back with Foxglove's reader. Prints one line per type; exits 1 on any
// difference.
//   node golden_cdr.mjs DIR
import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
const { ros2jazzy } = require("@foxglove/rosmsg-msgs-common");
const { MessageReader, MessageWriter } = require("@foxglove/rosmsg2-serialization");

// The root definition and every one it uses, root first, as the writer wants them.
function definitions(root) {
  const out = [];
  const seen = new Set();
  const visit = (name) => {
    if (seen.has(name)) return;
    seen.add(name);
    const d = ros2jazzy[name];
    if (!d) throw new Error(`no definition of ${name}`);
    out.push(d);
    for (const f of d.definitions) if (f.isComplex) visit(f.type);
  };
  visit(root);
  return out;
}

const header = (sec, frame) => ({ stamp: { sec, nanosec: 987654321 }, frame_id: frame });
const roi = { x_offset: 10, y_offset: 20, height: 30, width: 40, do_rectify: true };
const v = { x: 1.5, y: -2.5, z: 1e-300 };
const p = { x: 0.1, y: 0.2, z: 0.3 };
const q = { x: 0, y: 0, z: 0.7071067811865476, w: 0.7071067811865476 };
const tf = { translation: v, rotation: q };
const stamped = { header: header(8, "world"), child_frame_id: "camera_link", transform: tf };
const field = (name, offset) => ({ name, offset, datatype: 7, count: 1 });
const cloudData = Uint8Array.from({ length: 72 }, (_, i) => (i * 7) & 0xff);

const messages = {
  Time: ["builtin_interfaces/Time", { sec: -5, nanosec: 999999999 }],
  Duration: ["builtin_interfaces/Duration", { sec: 7, nanosec: 1 }],
  Header: ["std_msgs/Header", header(1700000000, "camera_depth_optical_frame")],
  // ASCII: this writer sizes a string by its JavaScript (UTF-16) length, which is not its UTF-8 byte count.
  String: ["std_msgs/String", { data: "hello, ROS 2" }],
  PointField: ["sensor_msgs/PointField", { name: "rgb", offset: 16, datatype: 7, count: 1 }],
  PointCloud2: ["sensor_msgs/PointCloud2", {
    header: header(3, "map"), height: 2, width: 3, fields: [field("x", 0), field("y", 4), field("z", 8)],
    is_bigendian: false, point_step: 12, row_step: 36, data: cloudData, is_dense: true }],
  Image: ["sensor_msgs/Image", {
    header: header(4, "camera_color_optical_frame"), height: 2, width: 2, encoding: "rgb8", is_bigendian: 0,
    step: 6, data: Uint8Array.from([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]) }],
  RegionOfInterest: ["sensor_msgs/RegionOfInterest", roi],
  CameraInfo: ["sensor_msgs/CameraInfo", {
    header: header(5, "camera"), height: 480, width: 640, distortion_model: "plumb_bob",
    d: Float64Array.from([0.1, -0.25, 0.001, 0.002, 0.0]),
    k: Float64Array.from([525.0, 0, 319.5, 0, 525.0, 239.5, 0, 0, 1]),
    r: Float64Array.from([1, 0, 0, 0, 1, 0, 0, 0, 1]),
    p: Float64Array.from([525.0, 0, 319.5, 0, 0, 525.0, 239.5, 0, 0, 0, 1, 0]),
    binning_x: 1, binning_y: 2, roi }],
  JointState: ["sensor_msgs/JointState", {
    header: header(6, ""), name: ["pan", "tilt", ""], position: Float64Array.from([0.5, -0.25, 0]),
    velocity: Float64Array.from([0.01]), effort: new Float64Array(0) }],
  Vector3: ["geometry_msgs/Vector3", v],
  Point: ["geometry_msgs/Point", p],
  Quaternion: ["geometry_msgs/Quaternion", q],
  Pose: ["geometry_msgs/Pose", { position: p, orientation: q }],
  Transform: ["geometry_msgs/Transform", tf],
  TransformStamped: ["geometry_msgs/TransformStamped", stamped],
  TFMessage: ["tf2_msgs/TFMessage", { transforms: [stamped, { ...stamped, child_frame_id: "tool0" }] }],
  Clock: ["rosgraph_msgs/Clock", { clock: { sec: 42, nanosec: 17 } }],
  Log: ["rcl_interfaces/Log", {
    stamp: { sec: 9, nanosec: 0 }, level: 30, name: "camera_driver", msg: "frame dropped", file: "driver.cpp",
    function: "on_frame", line: 123 }],
};

// Typed arrays and plain arrays compare by their elements.
function same(a, b) {
  if (ArrayBuffer.isView(a) || Array.isArray(a)) {
    if (!(ArrayBuffer.isView(b) || Array.isArray(b)) || a.length !== b.length) return false;
    for (let i = 0; i < a.length; i++) if (!same(a[i], b[i])) return false;
    return true;
  }
  if (a && typeof a === "object") {
    if (!b || typeof b !== "object") return false;
    return Object.keys(a).every((k) => same(a[k], b[k]));
  }
  return a === b || (typeof a === "number" && typeof b === "number" && Number.isNaN(a) && Number.isNaN(b));
}

const dir = process.argv[2];
if (!dir) {
  console.error("usage: node golden_cdr.mjs DIR");
  process.exit(2);
}
let failures = 0;
for (const [name, [type, value]] of Object.entries(messages)) {
  const defs = definitions(type);
  const theirs = new MessageWriter(defs).writeMessage(value);
  fs.writeFileSync(path.join(dir, `${name}.foxglove.cdr`), theirs);
  const oursPath = path.join(dir, `${name}.gpipm.cdr`);
  if (!fs.existsSync(oursPath)) {
    console.log(`${name}: wrote ${theirs.length} bytes (no gpipm bytes to compare)`);
    continue;
  }
  const ours = new Uint8Array(fs.readFileSync(oursPath));
  // XCDR1 may end in up to 3 bytes of padding that the header's options count; compare what both hold.
  const n = Math.min(ours.length, theirs.length);
  let at = -1;
  for (let i = 0; i < n; i++) if (i !== 3 && ours[i] !== theirs[i]) { at = i; break; }
  const lengthsAgree = ours.length - (ours[3] & 3) === theirs.length - (theirs[3] & 3);
  let decoded = false;
  try {
    decoded = same(value, new MessageReader(defs).readMessage(ours));
  } catch (e) {
    console.log(`${name}: Foxglove cannot read gpipm's bytes: ${e.message}`);
  }
  if (at >= 0 || !lengthsAgree || !decoded) {
    failures++;
    console.log(`${name}: DIFFERENT (gpipm ${ours.length} bytes, Foxglove ${theirs.length}` +
      (at >= 0 ? `, first difference at byte ${at}: ${ours[at]} vs ${theirs[at]}` : "") +
      (decoded ? "" : ", gpipm's bytes do not decode to the values") + ")");
  } else {
    console.log(`${name}: same ${theirs.length} bytes, and Foxglove reads gpipm's back`);
  }
}
process.exit(failures ? 1 : 0);

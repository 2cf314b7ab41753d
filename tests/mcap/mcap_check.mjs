// Reads a viewplan run's .mcap with libraries that know nothing of viewplan (@mcap/core,
// @foxglove/rosmsg, @foxglove/rosmsg2-serialization: what Foxglove itself uses) and checks
// it against the run's CSVs:
//
//   node mcap_check.mjs RUNS_DIR/<strategy>-seed<N>   (a lockstep run at --rate RATE)
//
// The file: ros2 profile, indexed (chunk indexes, a Statistics record whose counts are
// the messages read), every CRC right (the stream reader checks them). Every channel:
// cdr messages, a ros2msg schema, offered_qos_profiles and topic_type_hash metadata.
// Every message of every channel decodes with its schema, each channel covers the run's
// instants (every one for the lockstep topics, nearly all for the volatile ROS 2
// outputs, see coverage()), and each channel's values are the run's: poses, foot estimates, truth, views, observation counts and feature
// positions equal the CSV's numbers exactly (the CSVs print doubles round-trip exact),
// camera infos and static frames are what docs/ros2.md says; /clock steps through the
// instants in order. Exits 1 naming what differs.
import { readFileSync } from "node:fs";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";

const [base, rateText = "100"] = process.argv.slice(2);
if (!base) {
  console.error("usage: node mcap_check.mjs RUNS_DIR/<strategy>-seed<N> [RATE]");
  process.exit(2);
}
const rate = Number(rateText);
const failures = [];
const check = (ok, what) => {
  if (!ok) failures.push(what);
  return ok;
};

function readCsv(path) {
  const [head, ...lines] = readFileSync(path, "utf8").trim().split("\n");
  const names = head.split(",");
  return lines.map((line) => Object.fromEntries(line.split(",").map((v, i) => [names[i], v])));
}
const rows = new Map(readCsv(`${base}.csv`).map((row) => [Number(row.instant), row]));
const features = new Map();  // instant -> id -> row
for (const row of readCsv(`${base}-features.csv`)) {
  const k = Number(row.instant);
  if (!features.has(k)) features.set(k, new Map());
  if (!features.get(k).has(row.id)) features.get(k).set(row.id, row);
}
const num = (text) => (text === "" ? NaN : Number(text));
const same = (value, text, what) => check(value === num(text), `${what}: ${value} in the mcap, ${text} in the CSV`);

// --- The file itself.
const bytes = readFileSync(`${base}.mcap`);
const stream = new McapStreamReader({ validateCrcs: true });
stream.append(new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength));
let streamed = 0;
for (let record; (record = stream.nextRecord()); ) if (record.type === "Message") ++streamed;
check(stream.done(), "the stream reader did not reach the end magic");
const reader = await McapIndexedReader.Initialize({
  readable: {
    size: async () => BigInt(bytes.byteLength),
    read: async (offset, length) => new Uint8Array(bytes.buffer, bytes.byteOffset + Number(offset), Number(length)),
  },
});
check(reader.header.profile === "ros2", `profile '${reader.header.profile}', want ros2`);
const statistics = reader.statistics;
if (!check(statistics !== undefined, "no Statistics record in the summary")) finish();
check(reader.chunkIndexes.length > 0 && reader.chunkIndexes.length === statistics.chunkCount,
      `${reader.chunkIndexes.length} chunk indexes, statistics say ${statistics.chunkCount}`);
check(statistics.channelCount === reader.channelsById.size, "statistics' channel count");
check(statistics.schemaCount === reader.schemasById.size, "statistics' schema count");

// --- Channels and their decoders.
const channels = new Map();  // topic -> {reader, messages: [{time, value}]}
for (const channel of reader.channelsById.values()) {
  const schema = reader.schemasById.get(channel.schemaId);
  const where = `channel ${channel.topic}`;
  check(channel.messageEncoding === "cdr", `${where}: message encoding ${channel.messageEncoding}`);
  check(schema?.encoding === "ros2msg", `${where}: schema encoding ${schema?.encoding}`);
  check(/reliability: [12]\n/.test(channel.metadata.get("offered_qos_profiles") ?? ""),
        `${where}: no offered_qos_profiles`);
  check(/^RIHS01_[0-9a-f]{64}$/.test(channel.metadata.get("topic_type_hash") ?? ""),
        `${where}: no topic_type_hash`);
  const text = new TextDecoder().decode(schema.data);
  channels.set(channel.topic, { id: channel.id, type: schema.name,
                                decoder: new MessageReader(parse(text, { ros2: true })), messages: [] });
}
let read = 0;
const byId = new Map([...channels.values()].map((c) => [c.id, c]));
for await (const message of reader.readMessages({ validateCrcs: true })) {
  ++read;
  const channel = byId.get(message.channelId);
  try {
    channel.messages.push(channel.decoder.readMessage(message.data));
  } catch (error) {
    check(false, `a message on ${[...channels].find(([, c]) => c === channel)[0]} does not decode: ${error}`);
  }
}
check(read === Number(statistics.messageCount) && streamed === read,
      `${read} messages indexed, ${streamed} streamed, statistics say ${statistics.messageCount}`);
for (const [topic, channel] of channels) {
  check(Number(statistics.channelMessageCounts.get(channel.id)) === channel.messages.length,
        `${topic}: statistics' count`);
}

// --- Each channel against the run.
const ns = "/viewplan";
const strategy = (base.match(/(S[123])-seed[0-9]+$/) ?? [])[1];
const cameras = ["wide", "tele"];
const estimates = strategy === "S3" ? ["localization", "tracker"] : ["coupled"];
const expected = [
  "/clock", "/tf", "/tf_static", `${ns}/robot/pose`, `${ns}/robot/true_pose`, `${ns}/joint_states`,
  `${ns}/markers/truth`, `${ns}/markers/estimate`, `${ns}/world/truth`,
  ...estimates.map((name) => `${ns}/estimate/${name}`),
  ...cameras.flatMap((cam) => [`${ns}/markers/camera/${cam}`, `${ns}/camera/${cam}/command`,
                               `${ns}/camera/${cam}/measurement`,
                               `${ns}/camera/${cam}/left/camera_info`, `${ns}/camera/${cam}/right/camera_info`]),
];
check(JSON.stringify([...channels.keys()].sort()) === JSON.stringify([...expected].sort()),
      `channels ${[...channels.keys()].sort()}, want ${[...expected].sort()}`);

const instantOf = (stamp) => Math.round((stamp.sec + stamp.nanosec * 1e-9) * rate);
const messagesOf = (topic) => {
  const messages = channels.get(topic)?.messages ?? [];
  check(messages.length > 0, `no messages on ${topic}`);
  return messages;
};
// The recorder's own inputs are lockstep topics (reliable, transient local, a whole run
// deep): the recording has every instant of them. The ROS 2 outputs are volatile and
// keep-last 10 or 100, as ROS 2 offers them, so a recorder that falls behind under load
// can miss some, as rosbag2 would: of those, nearly all (9 in 10) must be there.
const lockstepTopics = new Set([`${ns}/world/truth`, ...estimates.map((e) => `${ns}/estimate/${e}`),
  ...cameras.flatMap((cam) => [`${ns}/camera/${cam}/command`, `${ns}/camera/${cam}/measurement`])]);
function coverage(topic, have) {
  const missing = [...rows.keys()].filter((k) => !have.has(k));
  if (lockstepTopics.has(topic)) {
    check(missing.length === 0, `${topic}: nothing of instants ${missing.slice(0, 5)}...`);
  } else {
    check(missing.length * 10 <= rows.size,
          `${topic}: ${rows.size - missing.length} of ${rows.size} instants, want nearly all`);
  }
}
/** The last message of each instant (the estimate before the first measurement shares
 *  instant 0's stamp with the one after it), checked to cover the CSV's instants. */
function byInstant(topic, instant, messages = messagesOf(topic)) {
  const last = new Map();
  for (const message of messages) last.set(instant(message), message);
  coverage(topic.replace(/ \(.*\)$/, ""), last);
  return last;
}
function eachRow(map, compare) {
  for (const [k, message] of map) {
    const row = rows.get(k);
    if (check(row !== undefined, `instant ${k} is not in the CSV`)) compare(message, row, k);
  }
}
const samePoint = (p, row, prefix, what) =>
  ["x", "y", "z"].forEach((axis) => same(p[axis], row[`${prefix}_${axis}`], `${what} ${axis}`));

// The lockstep world's simulation time: instant k at k / rate, each once, in order.
const clocks = messagesOf("/clock").map((m) => instantOf(m.clock));
check(clocks.every((k, i) => rows.has(k) && (i === 0 || k > clocks[i - 1])),
      `/clock: instants ${clocks.slice(0, 4)}...${clocks.slice(-4)}, want the CSV's, in order`);
coverage("/clock", new Set(clocks));
eachRow(byInstant(`${ns}/robot/true_pose`, (m) => instantOf(m.header.stamp)), (m, row, k) =>
  samePoint(m.pose.position, row, "true_head", `true_pose of ${k}`));
eachRow(byInstant(`${ns}/robot/pose`, (m) => instantOf(m.header.stamp)), (m, row, k) =>
  samePoint(m.pose.pose.position, row, "est_head", `pose of ${k}`));
eachRow(byInstant(`${ns}/world/truth`, (m) => m.instant), (m, row, k) => {
  same(m.support_foot_pose.position.x, row.true_foot_x, `truth foot x of ${k}`);
  same(m.support_foot_pose.position.y, row.true_foot_y, `truth foot y of ${k}`);
  same(m.support_foot_heading, row.true_foot_theta, `truth foot theta of ${k}`);
  samePoint(m.head_pose.position, row, "true_head", `truth head of ${k}`);
});
const footOf = (m) => m.transforms.find((t) => t.child_frame_id === "base_footprint");
eachRow(byInstant("/tf", (m) => instantOf(footOf(m).header.stamp), messagesOf("/tf").filter(footOf)),
        (m, row, k) => {
          same(footOf(m).transform.translation.x, row.est_foot_x, `tf base_footprint x of ${k}`);
          same(footOf(m).transform.translation.y, row.est_foot_y, `tf base_footprint y of ${k}`);
        });
for (const name of estimates) {
  const topic = `${ns}/estimate/${name}`;
  const after = messagesOf(topic).filter((m) => !m.prior);
  const map = byInstant(topic, (m) => m.instant, after);
  if (name !== "tracker") {
    eachRow(map, (m, row, k) => {
      ["x", "y", "theta"].forEach((axis, i) =>
        same(m.robot[i], row[`est_foot_${axis}`], `${name} estimate foot ${axis} of ${k}`));
    });
  }
}
for (const cam of cameras) {
  const joints = messagesOf(`${ns}/joint_states`).filter((m) => m.name[0] === `${cam}_pan`);
  eachRow(byInstant(`${ns}/joint_states (${cam})`, (m) => instantOf(m.header.stamp), joints),
          (m, row, k) => {
            same(m.position[0], row[`${cam}_pan`], `${cam} joint pan of ${k}`);
            same(m.position[1], row[`${cam}_tilt`], `${cam} joint tilt of ${k}`);
          });
  eachRow(byInstant(`${ns}/camera/${cam}/command`, (m) => m.instant), (m, row, k) => {
    same(m.pan, row[`${cam}_pan`], `${cam} command pan of ${k}`);
    same(m.tilt, row[`${cam}_tilt`], `${cam} command tilt of ${k}`);
  });
  eachRow(byInstant(`${ns}/camera/${cam}/measurement`, (m) => m.instant), (m, row, k) => {
    same(m.pan, row[`${cam}_pan`], `${cam} measurement pan of ${k}`);
    same(m.observations.length, row[`${cam}_observations`], `${cam} observations of ${k}`);
  });
  for (const eye of ["left", "right"]) {
    for (const info of messagesOf(`${ns}/camera/${cam}/${eye}/camera_info`)) {
      check(info.header.frame_id === `${cam}_${eye}_optical` && info.k[0] > 0 &&
            (eye === "left" ? info.p[3] === 0 : info.p[3] < 0),
            `${cam} ${eye} camera_info: frame ${info.header.frame_id}, fx ${info.k[0]}, Tx ${info.p[3]}`);
    }
  }
  for (const markers of messagesOf(`${ns}/markers/camera/${cam}`)) {
    check(markers.markers.length > 0 && markers.markers.every((m) => m.header.frame_id !== ""),
          `${cam} camera markers: empty, or without a frame`);
  }
}
const statics = new Set(messagesOf("/tf_static").flatMap((m) => m.transforms.map((t) => t.child_frame_id)));
for (const cam of cameras) {
  for (const frame of ["camera_optical", "left_optical", "right_optical"]) {
    check(statics.has(`${cam}_${frame}`), `/tf_static has no ${cam}_${frame}`);
  }
}
for (const [which, prefix] of [["truth", "true"], ["estimate", "est"]]) {
  const topic = `${ns}/markers/${which}`;
  eachRow(byInstant(topic, (m) => instantOf(m.markers[0].header.stamp),
                    messagesOf(topic).filter((m) => m.markers.length > 0)), (m, row, k) => {
    for (const marker of m.markers) {
      const feature = features.get(k)?.get(String(marker.id));
      if (check(feature !== undefined, `${topic}: feature ${marker.id} of ${k} is not in the features CSV`)) {
        samePoint(marker.pose.position, feature, prefix, `${topic} feature ${marker.id} of ${k}`);
      }
    }
  });
}
finish();

function finish() {
  if (failures.length > 0) {
    console.error(`mcap_check: ${base}.mcap: ${failures.length} checks failed`);
    for (const failure of failures.slice(0, 25)) console.error(`  ${failure}`);
    process.exit(1);
  }
  console.log(`mcap_check: ${base}.mcap: ${read} messages on ${channels.size} channels, ` +
              `${reader.chunkIndexes.length} chunks; all checks passed`);
  process.exit(0);
}

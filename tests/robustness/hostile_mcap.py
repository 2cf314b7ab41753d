#!/usr/bin/env python3
"""Hostile MCAP files given to `viewplan replay`: each exits 1 or 2 within a second with a
message naming the file and the byte where it goes wrong (or what is wrong with the file as
a whole), never a signal or a hang, and before any DDS participant is made (issue 41).

    hostile_mcap.py VIEWPLAN_BIN_DIR DOMAIN

The files are built here, record by record, as MCAP's specification lays them out
(https://mcap.dev/spec): a well-formed one first, which `viewplan replay` must play (so that
the hostile ones fail for what they break, not for something all of them share), then each
with one thing broken.
"""
import os
import random
import struct
import subprocess
import sys
import tempfile
import time

bin_dir, domain = sys.argv[1], sys.argv[2]
viewplan = os.path.join(bin_dir, "viewplan")
MAGIC = b"\x89MCAP0\r\n"


def record(opcode, body):
    return struct.pack("<BQ", opcode, len(body)) + body


def text(value):
    data = value.encode()
    return struct.pack("<I", len(data)) + data


HEADER = record(0x01, text("") + text("hostile_mcap.py"))
SCHEMA = record(0x03, struct.pack("<H", 1) + text("std_msgs/msg/String") + text("ros2msg") +
                text("string data\n"))
DATA_END = record(0x0F, struct.pack("<I", 0))
FOOTER = record(0x02, struct.pack("<QQI", 0, 0, 0))  # no summary


def channel(schema_id, channel_id=0):
    return record(0x04, struct.pack("<HH", channel_id, schema_id) + text("/chatter") +
                  text("cdr") + struct.pack("<I", 0))


def message(channel_id, log_time):
    cdr = b"\x00\x01\x00\x00" + struct.pack("<I", 3) + b"hi\x00"  # std_msgs/String "hi"
    return record(0x05, struct.pack("<HIQQ", channel_id, 0, log_time, log_time) + cdr)


def chunk(records):
    body = b"".join(records)
    return record(0x06, struct.pack("<QQQI", 0, 0, len(body), 0) + text("") +
                  struct.pack("<Q", len(body)) + body)


def mcap(*records):
    return MAGIC + b"".join(records) + FOOTER + MAGIC


GOOD = mcap(HEADER, SCHEMA, channel(1), message(0, 1000), message(0, 2000), DATA_END)
# (name, bytes, what stderr must say besides the file's path)
HOSTILE = [
    ("empty", b"", "too short"),
    ("magic only", MAGIC, "too short"),
    ("random bytes", random.Random(41).randbytes(5000), "no MCAP magic at byte 0"),
    ("random bytes between magics", MAGIC + random.Random(42).randbytes(5000) + MAGIC,
     "no footer at byte"),
    ("cut short", GOOD[:len(GOOD) // 2], "no MCAP magic at its end"),
    ("a record length of 2^62",
     MAGIC + struct.pack("<BQ", 0x01, 1 << 62) + GOOD[len(MAGIC) + 9:],
     "the record at byte 8: it runs past the end"),
    ("a text length of 2^32 - 1",
     mcap(HEADER, record(0x03, struct.pack("<HI", 1, 0xFFFFFFFF) + b"std"), DATA_END),
     f"the record at byte {len(MAGIC) + len(HEADER)}: a field past the end"),
    ("a channel whose schema is nowhere", mcap(HEADER, channel(7), message(0, 1000), DATA_END),
     "schema 7, which no schema record before it defines"),
    ("a message whose channel is nowhere",
     mcap(HEADER, SCHEMA, channel(1), message(5, 1000), DATA_END),
     "a message of channel 5, which no channel record before it defines"),
    ("a chunk inside a chunk",
     mcap(HEADER, SCHEMA, channel(1), chunk([chunk([message(0, 1000)])]), DATA_END),
     "a chunk inside a chunk"),
    ("a footer that points outside",
     MAGIC + HEADER + DATA_END + record(0x02, struct.pack("<QQI", 1 << 40, 0, 0)) + MAGIC,
     "outside the file's records"),
    ("no data end", MAGIC + HEADER + SCHEMA + channel(1) + MAGIC, "no footer at byte"),
    ("a log time 2^62 ns after the first",
     mcap(HEADER, SCHEMA, channel(1), message(0, 0), message(0, 1 << 62), DATA_END),
     "would take longer than a day"),
]

failures = []
work = tempfile.mkdtemp(prefix="hostile_mcap.")
environment = {k: v for k, v in os.environ.items() if k != "ROS_DOMAIN_ID"}


def replay(path, timeout):
    start = time.monotonic()
    done = subprocess.run([viewplan, "replay", path, "--domain", domain, "--delay", "0",
                           "--quiet"], capture_output=True, text=True, timeout=timeout,
                          env=environment)
    return done, time.monotonic() - start


good = os.path.join(work, "good.mcap")
with open(good, "wb") as out:
    out.write(GOOD)
done, _ = replay(good, 60)
if done.returncode != 0:
    failures.append(f"the well-formed file: exit {done.returncode}, {done.stderr.strip()}")

for index, (name, data, says) in enumerate(HOSTILE):
    path = os.path.join(work, f"hostile-{index}.mcap")
    with open(path, "wb") as out:
        out.write(data)
    try:
        done, took = replay(path, 10)
    except subprocess.TimeoutExpired:
        failures.append(f"{name}: no exit within 10 s")
        continue
    problems = []
    if done.returncode not in (1, 2):
        problems.append(f"exit {done.returncode} (a signal if negative), not 1 or 2")
    if path not in done.stderr:
        problems.append("stderr does not name the file")
    if says not in done.stderr:
        problems.append(f"stderr does not say '{says}'")
    if took > 1.0:
        problems.append(f"took {took:.2f} s, not within a second")
    if problems:
        failures.append(f"{name}: {'; '.join(problems)}: {done.stderr.strip()}")
    else:
        print(f"ok: {name}: exit {done.returncode} in {took:.2f} s: {done.stderr.strip()}")

for failure in failures:
    print("FAIL:", failure)
sys.exit(1 if failures else 0)

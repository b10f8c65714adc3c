#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into tests/fuzz/corpus/ (run once; the files are
committed; a long run's new inputs are merged in afterwards with -merge=1, see README.md).
can_frame_decode_fuzz: one config byte, then 12-byte records [control, id lo, id hi, dlc, data x 8]
(see the target's header comment). candump_line_fuzz: one log line per file, without its newline.
The file targets: their header comments say how each reads its input (the binary formats: a mode
byte, then the file or edits to a valid one, binary_edits.hpp)."""
import glob
import os
import random
import re
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

# (index in kFrameSet, id, Data ID, signals as (start, length, signed, raw value)); the index is the
# message's position in frame_set.hpp's kFrameSet (DBC order), the target's selector.
MESSAGES = [
    (0, 0x110, 0x10, [(16, 16, False, 8000), (32, 16, True, -250), (48, 1, False, 1)]),
    (1, 0x120, 0x20, [(16, 24, True, 16667), (40, 16, False, 15000), (56, 1, False, 1)]),
    (2, 0x121, 0x21, [(16, 16, False, 400), (32, 24, True, -20000), (56, 8, False, 120)]),
    (3, 0x122, 0x22, [(16, 8, False, 2)]),
    (4, 0x210, 0x90, [(12, 4, False, 2), (16, 16, True, 6500), (32, 4, False, 3),
                      (36, 12, False, 0x011), (48, 16, False, 8000)]),
    (5, 0x211, 0x91, [(16, 12, True, 350), (28, 12, True, -120), (40, 12, True, 2047),
                      (52, 12, True, -2048)]),
    (6, 0x212, 0x92, [(16, 12, True, 0), (28, 12, True, 1), (40, 12, True, -1),
                      (52, 12, True, 800)]),
    (7, 0x213, 0x93, [(16, 12, True, 125), (28, 12, True, -300), (40, 12, True, 2047),
                      (52, 12, True, -2048)]),
    (10, 0x220, 0xA0, [(12, 4, False, 3), (16, 16, True, 9000), (32, 4, False, 15),
                       (36, 4, False, 1), (40, 8, False, 42), (48, 16, False, 6000)]),
    (11, 0x230, 0xB0, [(16, 16, False, 3), (32, 16, False, 4321), (48, 16, False, 65535)]),
    (13, 0x232, 0xB2, [(12, 1, False, 1), (13, 1, False, 1), (16, 8, False, 17), (32, 16, False, 3)]),
    # A paired channel's record frames: channel A (master) 0x240..0x242, channel B (checker) 0x244..0x246.
    (14, 0x240, 0xC0, [(12, 10, False, 3), (22, 10, False, 1023), (32, 32, False, 0xFFFFFFFE)]),
    (15, 0x241, 0xC1, [(16, 32, False, 0x9E3779B9), (48, 16, False, 0xFFFF)]),
    (16, 0x242, 0xC2, [(16, 16, False, 0x8000), (32, 32, False, 1)]),
    (17, 0x244, 0xC4, [(12, 10, False, 1023), (22, 10, False, 0), (32, 32, False, 14)]),
    (18, 0x245, 0xC5, [(16, 32, False, 0), (48, 16, False, 1)]),
    (19, 0x246, 0xC6, [(16, 16, False, 0xFFFF), (32, 32, False, 0xC2B2AE35)]),
]
RAW_SELECTOR = 20  # selectors from here to 31 take the record's own id (kMessageCount is 20)
CRC_FIX = 0x20  # control bits above the 5-bit selector (the target's header comment)
DLC_FROM_BYTE = 0x40
RESET = 0x80


def crc8_h2f(data: bytes) -> int:
    reg = 0xFF
    for byte in data:
        reg ^= byte
        for _ in range(8):
            reg = ((reg << 1) ^ 0x2F) & 0xFF if reg & 0x80 else (reg << 1) & 0xFF
    return reg ^ 0xFF


def frame(data_id: int, signals, counter: int) -> bytes:
    payload = (counter & 0xF) << 8
    for start, length, _signed, raw in signals:
        payload |= (raw & ((1 << length) - 1)) << start
    data = bytearray(struct.pack("<Q", payload))
    data[0] = crc8_h2f(bytes(data[1:]) + bytes([data_id]))
    return bytes(data)


def record(control: int, can_id: int, dlc: int, data: bytes) -> bytes:
    return bytes([control, can_id & 0xFF, can_id >> 8, dlc]) + data


def can_seeds():
    seeds = {}
    for index, can_id, data_id, signals in MESSAGES:
        # Three in-sequence valid frames (counters 14, 15, 0: the wrap), selected by index.
        body = b"".join(record(index, can_id, 8, frame(data_id, signals, c)) for c in (14, 15, 0))
        seeds[f"valid_{can_id:03x}"] = bytes([2]) + body
    # Raw ids (selectors 20 and 21): inputs, an unknown id, a short DLC with CRC fixing.
    vm, tq = MESSAGES[0], MESSAGES[3]
    seeds["raw_ids"] = bytes([2]) + record(RAW_SELECTOR, 0x110, 8, frame(vm[2], vm[3], 1)) + \
        record(RAW_SELECTOR + 1, 0x7FF, 8, bytes(8)) + \
        record(CRC_FIX | DLC_FROM_BYTE | RAW_SELECTOR, 0x121, 5, frame(0x21, MESSAGES[2][3], 3)) + \
        record(RAW_SELECTOR + 1, 0x122, 8, frame(tq[2], tq[3], 4))
    # Counter paths: repeated, skipped, lost one, reset, with tolerance 3.
    tg = MESSAGES[1]
    seeds["counters_120"] = bytes([3]) + b"".join(
        record(1 | (RESET if c == 9 else 0), 0x120, 8, frame(tg[2], tg[3], c)) for c in (0, 0, 2, 7, 8, 9))
    # Out of range: DS wheel 9, DA level 5; CRC fixed by the control bit.
    seeds["out_of_range"] = bytes([2]) + record(CRC_FIX | 4, 0, 8, bytes([0, 0x20, 0, 0, 0x09, 0, 0, 0])) + \
        record(CRC_FIX | 10, 0, 8, bytes([0, 0x50, 0, 0, 0x0F, 0, 0xFF, 0]))
    # Both channels' records of two ticks as a pair sends them (the counter is the tick mod 16), by raw id.
    pair = b""
    for tick in (5, 6):
        for index, can_id, data_id, signals in MESSAGES[-6:]:
            pair += record(RAW_SELECTOR + (index % 2), can_id, 8, frame(data_id, signals, tick % 16))
    seeds["pair_records"] = bytes([2]) + pair
    return seeds


CANDUMP_LINES = {
    "classic": "(1579857014.345944) can0 123#DEADBEEF",
    "classic_empty": "(0000000001.000000) vcan0 7FF#",
    "classic_8_raw_dlc": "(1579857014.345944) can0 110#0011223344556677_F",
    "dotted_lower": "(1579857014.345944) can1 1ab#de.ad.be.ef",
    "nanoseconds": "(1700000000.123456789) vcan0 220#0102030405060708",
    "extended": "(1579857014.345944) can0 1FFFFFFF#CAFE",
    "remote": "(1579857014.345944) can0 123#R",
    "remote_len": "(1579857014.345944) can0 123#r4",
    "remote_raw_dlc": "(1.000000) can0 123#R8_9",
    "error_frame": "(1.000000) can0 20000004#0004000000000000",
    "fd": "(1700000000.123456789) vcan0 12345678##3AABBCCDDEEFF00112233",
    "fd_standard": "(1.000000) can0 121##0",
    "direction_rx": "(1.000000) can0 123#11.22.33.44.55.66.77.88_9 R",
    "direction_tx": "(1579857014.345944) can0 230#00 T",
    "tabs_crlf": "(1579857014.345944)\tcan0\t\t123#00\r",
    "max_time": "(9223372036.854775807) can0 000#00",
    "comment": "# candump log, not a frame",
}


REPO = os.path.dirname(os.path.dirname(HERE))


def fnv1a64(data: bytes) -> int:
    h = 0xcbf29ce484222325
    for b in data:
        h ^= b
        h = (h * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return h


def replay_seeds():
    # FuzzedDataProvider input: integers come from the end, strings from the front; random bytes
    # of a few lengths are decoded into logs of a few to a few hundred lines.
    rng = random.Random(20261224)
    seeds = {}
    for n in (16, 64, 256, 1024, 4096):
        for k in range(3):
            seeds[f"random_{n}_{k}"] = bytes(rng.getrandbits(8) for _ in range(n))
    # Mostly input frames at small steps (ops 0..6, time steps 0..3): low bytes at the end.
    seeds["inputs_only"] = bytes(rng.getrandbits(8) for _ in range(200)) + bytes([1, 2, 3, 0, 1, 2] * 300) + b"\x00\x00"
    return seeds


EXAMPLE_CONFIGS = {
    "empty": "",
    "prediction_off": "[prediction]\nenabled = false\n",
    "thresholds": "[alerts]\ncaution_dq = 0.6\nwarning_dq = 0.8\ncritical_dq = 1.0\nflange_angle_deg = 70\n"
                  "friction = 0.3\nhold_s = 2\nunloading_caution = 0.6\nunloading_warning = 0.8\n",
    "criteria": "[criteria]\ndrivers = [\"en14363_wheel_dq\", \"japanese_duration\"]\nalert_level = \"critical\"\n"
                "track_shift_alpha = 0.85\nduration_s = 0.05\n",
    "processing": "[processing]\nmode = \"duration\"\nwindow_m = 2\nmin_duration_s = 0.05\n[track]\ntransition_m = 150\n",
    "vehicle": "[vehicle]\nset = \"manchester\"\nvariants = [\"Kpz=hard\"]\ncreep = \"linear\"\ncontact = \"conical\"\n",
    "interfaces": "[interfaces]\ncan = \"vcan0\"\ndds = true\ndds_security = \"required\"\n[realtime]\n"
                  "priority = 80\ncpu = 1\nlock_memory = true\n",
    "inputs": "[inputs]\nspeed_stale_s = 0.1\ngeometry_stale_s = 1\nuntrusted_after_s = 30\n",
    "track_quality": "[track]\nquality = \"german-high\"\ntransition_m = 100\n",
    "track_quality_bad": "[track]\nquality = \"two words\"\n",
    "bad_key": "[alerts]\nwarning_dq = 9\n",
    "bad_syntax": "[alerts\nwarning_dq = = 1\n",
    "bad_utf8": "# \xff\xfe\n[alerts]\n",
}


def curving_map_bytes(nk, na):
    curv = [0.0] + [1.0 / r for r in (10000.0, 3000.0, 1000.0, 500.0)][:nk - 1]
    acc = [-1.0 + 0.5 * j for j in range(na)]
    settings = [0.150, 0.200, 0.25, 650 / 3.6, 250 / 3.6, 100.0, 4.0, 1.0, 0.002, 16.0, 650 / 3.6, 0.1 / 3.6, 0.05]
    payload = struct.pack("<I", nk) + b"".join(struct.pack("<d", x) for x in curv)
    payload += struct.pack("<I", na) + b"".join(struct.pack("<d", x) for x in acc)
    payload += b"".join(struct.pack("<d", x) for x in settings)
    for i in range(nk):
        for j in range(na):
            payload += struct.pack("<5dB", 0.1 * i + 0.05 * j, 0.02 * j, 50.0, 0.1, 5.0, 8 if (i + j) % 2 else 0)
    header = b"DRLMAP\0\0" + struct.pack("<IIQQQ", 1, 0, len(payload), 0x1234, fnv1a64(payload))
    return header + payload


def edit(op, offset, value=b""):
    return bytes([op, offset & 0xFF, offset >> 8]) + value


def binary_seeds(kind):
    seeds = {"unedited": bytes([0x07]), "unedited_raw_flags": bytes([0x01]), "empty": b""}
    rng = random.Random(sum(kind.encode()))
    # Edge doubles (op 2) and bytes at offsets across the header and the first part of the payload.
    for k, off in enumerate((8, 12, 16, 40, 44, 52, 60, 100, 200, 300, 500, 800)):
        seeds[f"edge_double_{off}"] = bytes([0x07]) + edit(2, off, bytes([k % 20]))
    seeds["set_bytes"] = bytes([0x07]) + b"".join(edit(0, rng.randrange(0, 1200), bytes([rng.getrandbits(8)])) for _ in range(6))
    seeds["truncate"] = bytes([0x07]) + edit(4, 600)
    seeds["insert"] = bytes([0x05]) + edit(5, 48, b"\x00")
    seeds["flip_no_fix"] = bytes([0x01]) + edit(6, 70, b"\x03")
    return seeds


def scenario_seeds():
    seeds = {}
    for path in sorted(glob.glob(os.path.join(REPO, "hil", "scenarios", "*.toml"))):
        text = open(path, encoding="utf-8").read()
        text = re.sub(r'^name\s*=.*$', 'name = "fuzz"', text, flags=re.M)
        text = re.sub(r'^monitor_config\s*=.*$', '', text, flags=re.M)
        seeds[os.path.splitext(os.path.basename(path))[0]] = text.encode()
    seeds["minimal"] = b'duration_s = 1\n[[route]]\nlength_m = 100\n[speed]\nconstant_kmh = 100\n'
    seeds["monitor_overrides"] = (b'duration_s = 2\n[monitor.alerts]\nwarning_dq = 0.9\n[monitor.criteria]\n'
                                  b'drivers = ["fra_wheel_lv"]\n[[route]]\nlength_m = 500\nradius_m = 1500\n'
                                  b'cant_mm = 100\nentry_transition_m = 0\nexit_transition_m = 100\n'
                                  b'[speed]\nby = "distance"\npoints = [[0, 100], [300, 200.5]]\n')
    return seeds


def profile_seeds():
    import math
    pts = [(y, 0.001 * y * y + 0.5 * math.sin(y / 7.0)) for y in range(-40, 41, 4)]
    seeds = {
        "comma": "y_mm,z_mm\n" + "".join(f"{y},{z:.4f}\n" for y, z in pts),
        "semicolon_comments": "# measured\n\n" + "".join(f"{y};{z:.4f}\n" for y, z in pts) + "# end\n",
        "blanks_decreasing": "".join(f"  {y}\t{z:.6e}\r\n" for y, z in reversed(pts)),
        "four_points": "0,0\n1,1\n2,4\n3,9\n",
        "bad_number": "y,z\n0,0\n1,1.2.3\n2,4\n3,9\n",
        "not_monotonic": "0,0\n2,1\n1,4\n3,9\n",
    }
    return {k: v.encode() for k, v in seeds.items()}


def irregularity_seeds():
    head = "distance_m,left_lateral_mm,right_lateral_mm,left_vertical_mm,right_vertical_mm\n"
    rows = "".join(f"{0.25 * i},{0.1 * (i % 5)},{-0.05 * i},{0.3},{-0.28}\n" for i in range(12))
    seeds = {
        "measured": head + rows,
        "comments_crlf": "# track\r\n" + head.replace("\n", "\r\n") + "0,0,0,0,0\r\n# mid\r\n0.5,1e-1,+2,-3,4\r\n",
        "two_rows": head + "0,0,0,0,0\n1,0,0,0,0\n",
        "spaces": " distance_m , left_lateral_mm,right_lateral_mm,left_vertical_mm,right_vertical_mm \n 0 , 1,2,3,4\n2,5,6,7,8\n",
        "not_increasing": head + "0,0,0,0,0\n0,1,1,1,1\n",
        "huge_distance": head + "0,0,0,0,0\n1e308,1,1,1,1\n",
    }
    return {k: v.encode() for k, v in seeds.items()}


def write_corpus(target, seeds):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    for name, data in seeds.items():
        with open(os.path.join(d, name), "wb") as f:
            f.write(data)


def main():
    write_corpus("replay_log_fuzz", replay_seeds())
    configs = {k: v.encode("utf-8", "surrogateescape") if "\xff" not in v else v.encode("latin-1")
               for k, v in EXAMPLE_CONFIGS.items()}
    configs["example"] = open(os.path.join(REPO, "firmware", "linux_port", "monitor.example.toml"), "rb").read()
    write_corpus("monitor_config_fuzz", configs)
    maps = binary_seeds("map")
    maps["set_inputs_hash"] = bytes([0x0F])
    maps["raw_small_map"] = bytes([0x00]) + curving_map_bytes(2, 2)
    maps["raw_map_3x4"] = bytes([0x08]) + curving_map_bytes(3, 4)
    write_corpus("curving_map_fuzz", maps)
    write_corpus("settings_block_fuzz", binary_seeds("settings"))
    write_corpus("contact_table_fuzz", binary_seeds("contact"))
    write_corpus("profile_csv_fuzz", profile_seeds())
    write_corpus("irregularity_csv_fuzz", irregularity_seeds())
    write_corpus("scenario_toml_fuzz", scenario_seeds())
    can_dir = os.path.join(HERE, "corpus", "can_frame_decode_fuzz")
    dump_dir = os.path.join(HERE, "corpus", "candump_line_fuzz")
    os.makedirs(can_dir, exist_ok=True)
    os.makedirs(dump_dir, exist_ok=True)
    for name, data in can_seeds().items():
        with open(os.path.join(can_dir, name), "wb") as f:
            f.write(data)
    for name, line in CANDUMP_LINES.items():
        with open(os.path.join(dump_dir, name), "wb") as f:
            f.write(line.encode())


if __name__ == "__main__":
    main()

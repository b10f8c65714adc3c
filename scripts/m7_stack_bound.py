#!/usr/bin/env python3
"""The Cortex-M7 image's worst-case stack depth, computed from GCC's own figures.

Reads the .su (-fstack-usage) and .ci (-fcallgraph-info=su, VCG call graphs) files of the objects
linked into the image (the link map names them; the build needs -DDERAIL_STACK_USAGE=ON), builds
the call graph and takes the deepest path from the reset handler and from every handler of the
vector table. Fails, naming what it found, on:
  - recursion (a cycle of calls: the functions of the cycle);
  - an indirect call whose caller has no entry in the committed table of targets, or a target that
    is neither compiled nor a library function of the table;
  - a function with dynamic stack (alloca, VLA) without a listed bound;
  - a callee that is neither compiled with the options nor in the table of library functions;
  - an exception handler of the vector table that the table does not give a priority;
  - a bound over the stack.
The table (--tables, JSON) gives the library functions' stack use with its source, the indirect
calls' targets, the dynamic bounds, the configurable exceptions' priority and the exception frame.

Nesting: the thread's worst path, plus for each priority level (lowest first) the deepest handler
of that level and one exception frame. Exceptions of one level do not preempt each other, so at
most one handler of each level is on the stack at once.

usage: m7_stack_bound.py --tables T.json --elf IMAGE.elf --map IMAGE.map [--measured BYTES]
       m7_stack_bound.py --tables T.json --ci A.ci [B.ci ...] --thread NAME [--handler NAME=PRIO ...]
                         --stack BYTES
(the .su files are beside the .ci files). Exit status 1 on any failure above, 2 on usage.
"""
import argparse
import json
import os
import re
import struct
import sys

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))  # --source-root
INDIRECT = "__indirect_call"
QUOTED = r'"((?:[^"\\]|\\.)*)"'
CI_NODE = re.compile(r"node: \{ title: " + QUOTED + r" label: " + QUOTED)
CI_EDGE = re.compile(r"edge: \{ sourcename: " + QUOTED + r" targetname: " + QUOTED + r"(?: label: " + QUOTED + r")?")
CI_FRAME = re.compile(r"^(.*)\\n(.*)\\n(\d+) bytes \(([\w,]+)\)$")
# Cortex-M exception numbers 1..15 (0 is the initial stack pointer); the rest are IRQ n-16.
SYSTEM_EXCEPTIONS = {1: "Reset", 2: "NMI", 3: "HardFault", 4: "MemManage", 5: "BusFault", 6: "UsageFault",
                     11: "SVCall", 12: "DebugMonitor", 14: "PendSV", 15: "SysTick"}
FIXED_PRIORITY = {"NMI": -2, "HardFault": -1}


class Failure(Exception):
    pass


def relative(path):
    """A source path as the repository names it (GCC writes what the build passed: absolute)."""
    return os.path.relpath(path, REPO) if os.path.isabs(path) and path.startswith(REPO + os.sep) else path


def local_title(title):
    """GCC titles a file-local function FILE:NAME; the file relative to the repository."""
    if ":" in title:
        path, name = title.rsplit(":", 1)
        return relative(path) + ":" + name
    return title


class Graph:
    def __init__(self):
        self.frames = {}  # title -> (bytes, qualifier, pretty name, location)
        self.calls = {}  # title -> [(callee title, call location)]
        self.declared = {}  # title -> pretty name, for callees defined elsewhere
        self.by_name = None

    def resolve(self, title):
        """The definitions a call to TITLE reaches. GCC titles weak and inline (COMDAT) functions
        FILE:NAME, as file-local ones, in the objects that define them; a call from another object
        names them by NAME alone: it reaches the copies of that name (the largest counts)."""
        if title in self.frames or title == INDIRECT:
            return [title]
        # The complete-object constructor or destructor (C1, D1) is an alias of the base-object one.
        base = re.sub(r"([CD])1(E|I)", r"\g<1>2\2", title, count=1)
        if base != title and any(t in self.frames for t in self.resolve(base)):
            return self.resolve(base)
        if self.by_name is None:
            self.by_name = {}
            for t in self.frames:
                self.by_name.setdefault(t.rsplit(":", 1)[-1], []).append(t)
        return self.by_name.get(title, [title]) if ":" not in title else [title]

    def read(self, ci_path):
        su_path = ci_path[:-3] + ".su"
        if not os.path.exists(su_path):
            raise Failure(f"{ci_path}: no {os.path.basename(su_path)} beside it")
        su = {}  # FILE:LINE:COLUMN:NAME -> [(bytes, qualifier)]: a function and its clones share one
        with open(su_path, encoding="utf-8") as f:
            for line in f:
                where, size, qualifier = line.rstrip("\n").split("\t")
                su.setdefault(where, []).append((int(size), qualifier))
        seen = set()
        with open(ci_path, encoding="utf-8") as f:
            for line in f:
                if m := CI_NODE.match(line):
                    self._node(ci_path, local_title(m[1]), m[2], su, seen)
                elif m := CI_EDGE.match(line):
                    self.calls.setdefault(local_title(m[1]), []).append((local_title(m[2]), relative_location(m[3])))
        if missing := sorted(set(su) - seen):
            raise Failure(f"{su_path}: functions the call graph does not have: {'; '.join(missing)}")

    def _node(self, ci_path, title, label, su, seen):
        m = CI_FRAME.match(label)
        if not m:
            self.declared.setdefault(title, label.split("\\n")[0])
            return
        pretty, location, size, qualifier = m[1], m[2], int(m[3]), m[4]
        key = f"{location}:{pretty}"
        if (size, qualifier) not in su.get(key, []):
            raise Failure(f"{ci_path}: {pretty} has {size} bytes ({qualifier}), its .su {su.get(key)}")
        seen.add(key)
        # An inline function is emitted in every object that uses it: the largest copy counts.
        old = self.frames.get(title)
        if old is None or size > old[0] or qualifier != "static":
            self.frames[title] = (max(size, old[0] if old else 0), qualifier, pretty, relative_location(location))


def relative_location(location):
    if not location:
        return ""
    parts = location.rsplit(":", 2)
    return ":".join([relative(parts[0])] + parts[1:]) if len(parts) == 3 else location


def listed(table, title):
    """TITLE's entry: by its title, or by its name for a weak or inline function's FILE:NAME."""
    return table.get(title, table.get(title.rsplit(":", 1)[-1]))


class Bound:
    """The deepest path from each function: its own frame plus its deepest callee's."""

    def __init__(self, graph, tables, init_array=(), overriders=()):
        self.graph, self.library = graph, tables.get("library", {})
        self.indirect, self.dynamic = tables.get("indirect", {}), tables.get("dynamic", {})
        self.recursion = tables.get("recursion", {})
        self.init_array, self.overriders = list(init_array), list(overriders)
        self.depth = {}  # title -> (bytes, path [(title, frame)])
        self.indirect_sites = []  # (caller, location, targets)
        self.recursive = []  # (title, activations) of the listed self-calls reached
        self.errors = []

    def frame(self, title):
        if title in self.graph.frames:
            size, qualifier, pretty, _ = self.graph.frames[title]
            if qualifier != "static":
                entry = listed(self.dynamic, title)
                if entry is None:
                    self.errors.append(f"{pretty} ({title}) has {qualifier} stack and no bound in the table")
                    return size
                if qualifier == "dynamic,bounded" and size > entry["bytes"]:
                    self.errors.append(f"{pretty}: GCC bounds its stack at {size} bytes, the table at {entry['bytes']}")
                return max(size, entry["bytes"])
            return size
        return self.library[title]["bytes"]

    def callees(self, title):
        out = []
        for callee, location in self.graph.calls.get(title, []):
            if callee != INDIRECT:
                out.extend(self.graph.resolve(callee))
                continue
            entry = listed(self.indirect, title)
            if entry is None:
                self.errors.append(f"indirect call at {location} in {self.pretty(title)} ({title}): "
                                   "no targets listed in the table")
                continue
            targets = self.targets(title, entry)
            self.indirect_sites.append((title, location, targets))
            out.extend(targets)
        return out

    def targets(self, caller, entry):
        """An indirect call's targets: the functions listed, the constructors (@init_array), and for
        each virtual method listed ("name(arguments)"), every function of that name and arguments
        that the image's vtables hold (overriders and their this-adjusting thunks)."""
        out = []
        for name in entry.get("targets", []):
            found = self.init_array if name == "@init_array" else self.graph.resolve(name)
            if not all(t in self.graph.frames or t in self.library for t in found):
                raise Failure(f"{name}, a listed target of {self.pretty(caller)}'s indirect calls, is not in the image")
            out.extend(found)
        # Targets one image links and another leaves out (a pair's cores): counted where linked.
        for name in entry.get("targets_if_linked", []):
            out.extend(t for t in self.graph.resolve(name) if t in self.graph.frames or t in self.library)
        for method in entry.get("virtual", []):
            found = [t for t in self.overriders if self.method_of(t).endswith("::" + method)]
            if not found:
                self.errors.append(f"{method}, a listed virtual method of {self.pretty(caller)}'s indirect calls, "
                                   "is in no vtable of the image")
            out.extend(found)
        return list(dict.fromkeys(out))

    def method_of(self, title):
        """The pretty name of the method a vtable entry is, a thunk by its target's name."""
        name = title.rsplit(":", 1)[-1]
        thunk = re.match(r"_ZTh[n]?\d+_(.*)$", name) or re.match(r"_ZTv[n]?\d+_n?\d+_(.*)$", name)
        if thunk:
            real = self.graph.resolve("_Z" + thunk[1])
            return self.pretty(real[0])
        return self.pretty(title)

    def name(self, title):
        """A function's name to print: a thunk as the method it adjusts 'this' for; a function whose
        label GCC garbles (static initialisers: "cpp)") by its symbol."""
        bare = title.rsplit(":", 1)[-1]
        if re.match(r"_ZT[hv]", bare):
            return "thunk to " + short(self.method_of(title))
        pretty = self.pretty(title)
        return short(pretty) if title not in self.library and "(" in pretty[:-1] else bare

    def pretty(self, title):
        if title in self.graph.frames:
            return self.graph.frames[title][2]
        return self.graph.declared.get(title, title)

    def of(self, title, stack=()):
        if title in self.depth:
            return self.depth[title]
        if title in stack:
            cycle = list(stack[stack.index(title):]) + [title]
            raise Failure("recursion: " + " -> ".join(f"{self.pretty(t)} ({t})" for t in cycle))
        if title not in self.graph.frames and title not in self.library:
            raise Failure(f"{self.pretty(title)} ({title}), called from {self.pretty(stack[-1]) if stack else '-'}: "
                          "not compiled with -fstack-usage and not in the table's library functions")
        own = self.frame(title)
        best = (0, [])
        activations = 1
        if title in self.graph.frames:  # a library function's figure includes what it calls
            for callee in dict.fromkeys(self.callees(title)):
                if callee == title and listed(self.recursion, title):
                    # A listed self-call: at most that many activations of it at once.
                    activations = listed(self.recursion, title)["activations"]
                    self.recursive.append((title, activations))
                    continue
                below = self.of(callee, stack + (title,))
                if below[0] > best[0]:
                    best = below
        self.depth[title] = (activations * own + best[0], [(title, own)] * activations + best[1])
        return self.depth[title]


# --- the image: its objects (the link map), its vector table and constructors (the ELF) ----------

def linked_objects(map_path, build):
    """The .ci files of the objects the link map loads: archive members and object files."""
    text = open(map_path, encoding="utf-8", errors="replace").read()
    members = set(re.findall(r"^(\S+\.a)\((\S+\.obj)\)(?=\s|$)", text.split("\nDiscarded input sections")[0], re.M))
    objects = set(re.findall(r"^LOAD (\S+\.obj)$", text, re.M))
    found = []
    for obj in sorted(objects):
        found.append(os.path.join(build, obj)[:-4] + ".ci")
    for archive, member in sorted(members):
        lib = os.path.basename(archive)
        if not (lib.startswith("lib") and lib.endswith(".a")):
            continue
        target_dir = os.path.join(build, os.path.dirname(archive), "CMakeFiles", lib[3:-2] + ".dir")
        if not os.path.isdir(target_dir):
            continue  # the toolchain's libraries (newlib, libgcc): the table's figures
        hits = [os.path.join(d, member[:-4] + ".ci") for d, _, files in os.walk(target_dir) if member in files]
        if len(hits) != 1:
            raise Failure(f"{archive}({member}): {len(hits)} objects of that name under {target_dir}")
        found.append(hits[0])
    for ci in found:
        if not os.path.exists(ci):
            raise Failure(f"{ci}: missing (configure the build with -DDERAIL_STACK_USAGE=ON)")
    return found


def read_elf(path):
    """The vector table, the constructors' table, the function symbols, the symbol values and the
    .comment of a 32-bit little-endian ELF (the image)."""
    data = open(path, "rb").read()
    if data[:6] != b"\x7fELF\x01\x01":
        raise Failure(f"{path}: not a 32-bit little-endian ELF")
    shoff, = struct.unpack_from("<I", data, 0x20)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x2E)
    heads = [struct.unpack_from("<IIIIIIIIII", data, shoff + i * shentsize) for i in range(shnum)]

    def string(table, offset):
        start = table[4] + offset
        return data[start:data.index(b"\0", start)].decode()

    sections = {string(heads[shstrndx], h[0]): h for h in heads}
    functions, values, sizes = {}, {}, {}  # address (thumb bit cleared) -> names; name -> value, size
    symtab, strtab = sections[".symtab"], sections[".strtab"]
    for i in range(symtab[5] // 16):
        name, value, size, info, _, _ = struct.unpack_from("<IIIBBH", data, symtab[4] + i * 16)
        name = string(strtab, name)
        values[name], sizes[name] = value, size
        if info & 0xF == 2:  # STT_FUNC
            functions.setdefault(value & ~1, []).append(name)

    def words(address, size):  # from the loaded section holding them
        for h in heads:
            if h[1] == 1 and h[3] <= address and address + size <= h[3] + h[5]:  # SHT_PROGBITS
                return list(struct.unpack_from(f"<{size // 4}I", data, h[4] + address - h[3]))
        raise Failure(f"{path}: nothing loaded at {address:#x}")

    vector = [n for n in values if n.endswith("kVectorTable")]
    if len(vector) != 1:
        raise Failure(f"{path}: no one vector table symbol (kVectorTable): {vector}")
    vectors = words(values[vector[0]], sizes[vector[0]])
    init_array = words(values["__init_array_start"], values["__init_array_end"] - values["__init_array_start"])
    # The functions the image's vtables point to: what a virtual call can reach.
    virtual = sorted({n for name in values if name.startswith("_ZTV") and sizes[name]
                      for address in words(values[name], sizes[name]) for n in functions.get(address & ~1, [])})
    comment = sections.get(".comment")
    comment = data[comment[4]:comment[4] + comment[5]].decode(errors="replace") if comment else ""
    return vectors, init_array, functions, values, comment, virtual


def image_roots(elf, graph, tables):
    """The vector table's handlers as roots: (title, exception, priority); Reset is the thread."""
    vectors, init_array, symbols, values, comment, virtual = read_elf(elf)
    config = tables.get("exceptions", {})
    # The library figures were read off this toolchain's newlib and libgcc.
    if tables.get("toolchain") and tables["toolchain"] not in comment:
        raise Failure(f"{elf} was not built by {tables['toolchain']}, the table's library figures' toolchain: "
                      "read them again from its disassembly")

    def function_at(address, what):
        names = symbols.get(address & ~1, [])
        known = [t for n in names for t in graph.resolve(n) if t in graph.frames]
        if not known:
            raise Failure(f"{what} at {address:#x} ({', '.join(names) or 'no symbol'}): not in the call graph")
        return known[0]

    roots = []
    for number, address in enumerate(vectors[1:], start=1):
        if address == 0:
            continue
        name = SYSTEM_EXCEPTIONS.get(number, f"IRQ{number - 16}")
        priority = None if name == "Reset" else \
            FIXED_PRIORITY.get(name, config.get("priority", {}).get(name, config.get("configurable_priority")))
        if name != "Reset" and priority is None:
            raise Failure(f"vector {number} ({name}): the table gives its priority no value")
        roots.append((function_at(address, f"vector {number} ({name})"), name, priority))
    constructors = [function_at(a, "constructor") for a in init_array]
    stack = values["__stack_top"] - values["__stack_bottom"] if "__stack_top" in values else None
    overriders = [t for n in virtual for t in graph.resolve(n) if t in graph.frames]
    return roots, constructors, stack, overriders


# --- the report ----------------------------------------------------------------------------------

def total(bound, roots, frame_bytes):
    """Thread depth plus, per priority level from the lowest, the deepest handler and one frame."""
    thread = [r for r in roots if r[2] is None]
    parts = [(bound.of(thread[0][0])[0], thread[0][0], "thread (Reset)")]
    levels = {}
    for title, name, priority in roots:
        if priority is None:
            continue
        depth = bound.of(title)[0]
        if priority not in levels or depth > levels[priority][0]:
            levels[priority] = (depth, title, name)
    for priority in sorted(levels, reverse=True):
        depth, title, name = levels[priority]
        parts.append((depth + frame_bytes, title, f"priority {priority} ({name}): {depth} + {frame_bytes} B frame"))
    return sum(p[0] for p in parts), parts


def short(pretty):
    """A function's name without its return type and parameters (a template's [with ...] kept)."""
    if pretty.startswith("("):
        return re.sub(r"/\S+/", "", pretty)
    text, depth, start = pretty.removeprefix("virtual "), 0, 0
    for i, c in enumerate(text):
        if c in "<[":
            depth += 1
        elif c in ">]":
            depth -= 1
        elif c == " " and depth == 0:
            start = i + 1
        elif c == "(" and depth == 0 and i > start:
            with_ = text.find(" [with ")
            return text[start:i] + (text[with_:] if with_ > 0 else "")
    return text


def report(bound, roots, tables, stack, measured, source):
    exceptions = tables.get("exceptions", {})
    result, parts = total(bound, roots, exceptions.get("frame_bytes", 0))
    if bound.errors:
        raise Failure("; ".join(dict.fromkeys(bound.errors)))
    name = bound.name
    print(f"m7-stack-bound: {source}: {len(bound.depth)} functions reached of {len(bound.graph.frames)} compiled")
    print("roots (worst depth):")
    for title, exception, priority in roots:
        where = "thread" if priority is None else f"priority {priority}"
        print(f"  {exception + ' (' + where + ')':28} {name(title):36} {bound.of(title)[0]:7} B")
    print("bound: " + " + ".join(f"{d} B {what}" for d, _, what in parts) + f" = {result} B")
    for depth, title, what in parts:
        print(f"worst path, {what.split(':')[0]} (frame, function, where):")
        for t, frame in bound.of(title)[1]:
            where = bound.graph.frames[t][3] if t in bound.graph.frames else "library (the table)"
            print(f"  {frame:6} B  {name(t)}  {where}")
    sites = {}
    for caller, location, targets in bound.indirect_sites:
        sites.setdefault(caller, (set(), targets))[0].add(location)
    print(f"indirect calls: {sum(len(v[0]) for v in sites.values())} sites in {len(sites)} functions")
    for caller in sorted(sites, key=name):
        locations, targets = sites[caller]
        print(f"  {name(caller)} ({', '.join(sorted(locations))})")
        print(f"    -> {', '.join(dict.fromkeys(f'{name(t)} {bound.of(t)[0]} B' for t in targets))}")
    for title, activations in dict.fromkeys(bound.recursive):
        print(f"listed recursion: {name(title)}, at most {activations} activations "
              f"({listed(bound.recursion, title)['why']})")
    unreached = sorted({bound.pretty(t).removeprefix("virtual ") for t in bound.overriders if t not in bound.depth})
    if unreached:
        print(f"in the image's vtables, reached by no listed call: {', '.join(unreached)}")
    used = sorted(t for t in bound.depth if t not in bound.graph.frames)
    print("library functions (the table's figures): " + ", ".join(f"{t} {bound.library[t]['bytes']} B" for t in used))
    if exceptions.get("assumption"):
        print(f"assumption: {exceptions['assumption']}")
    line = f"bound {result} B"
    if stack is not None:
        line += f" of the {stack} B stack ({100 * result / stack:.1f} %)"
    if measured is not None:
        line += f"; measured high water {measured} B"
    print(line)
    if stack is not None and result > stack:
        raise Failure(f"the bound {result} B exceeds the {stack} B stack")
    return result


def main():
    parser = argparse.ArgumentParser(usage=__doc__.split("usage: ")[1].split("(the .su")[0])
    parser.add_argument("--tables", required=True)
    parser.add_argument("--elf")
    parser.add_argument("--map")
    parser.add_argument("--build", help="the build tree the map's paths are relative to (default: the map's)")
    parser.add_argument("--ci", nargs="+", default=[])
    parser.add_argument("--thread")
    parser.add_argument("--handler", action="append", default=[], help="NAME=PRIORITY")
    parser.add_argument("--stack", type=int)
    parser.add_argument("--measured", type=int)
    parser.add_argument("--source-root", help="the sources the build compiled (default: this repository)")
    args = parser.parse_args()
    if bool(args.elf) != bool(args.map) or bool(args.elf) == bool(args.ci) or (args.ci and not args.thread):
        parser.print_usage(sys.stderr)
        return 2
    global REPO
    REPO = os.path.abspath(args.source_root or REPO)
    try:
        with open(args.tables, encoding="utf-8") as f:
            tables = json.load(f)
        graph = Graph()
        if args.elf:
            build = args.build or infer_build(args.map)
            for ci in linked_objects(args.map, build):
                graph.read(ci)
            roots, constructors, stack, overriders = image_roots(args.elf, graph, tables)
            stack = args.stack or stack
            source = relative(os.path.abspath(args.elf))
        else:
            for ci in args.ci:
                graph.read(ci)
            roots = [(args.thread, "Reset", None)]
            for h in args.handler:
                name, priority = h.rsplit("=", 1)
                roots.append((name, name, int(priority)))
            constructors, stack, source, overriders = [], args.stack, "given call graphs", []
        bound = Bound(graph, tables, constructors, overriders)
        report(bound, roots, tables, stack, args.measured, source)
    except Failure as e:
        print(f"m7-stack-bound: FAILED: {e}", file=sys.stderr)
        return 1
    return 0


def infer_build(map_path):
    """The build tree: the link runs in it, and the map sits in the image's folder under it."""
    here = os.path.dirname(os.path.abspath(map_path))
    while here != os.path.dirname(here):
        if os.path.exists(os.path.join(here, "CMakeCache.txt")):
            return here
        here = os.path.dirname(here)
    raise Failure(f"{map_path}: no build tree (CMakeCache.txt) above it")


if __name__ == "__main__":
    sys.exit(main())

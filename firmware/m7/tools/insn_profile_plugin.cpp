// insn_profile_plugin: a QEMU TCG plugin that counts how often each guest instruction executes and
// writes, at exit, one line per executed instruction: "<address hex> <count> <disassembly>". The
// profile script (scripts/m7-profile.sh) turns that into the image's instruction mix and its
// instructions per function, for the cycle estimate of the Cortex-M7. A host tool, built with the
// host's compiler; not part of the image.
//
// Written against QEMU's plugin API version 1 (QEMU 4.2 to 8.x; Debian 12 ships 7.2): only the few
// entry points below, declared here, so that no QEMU development header is needed.
//   qemu-system-arm ... -plugin ./libinsn_profile_plugin.so,out=FILE
#include <cinttypes>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>

extern "C" {
typedef std::uint64_t qemu_plugin_id_t;
struct qemu_info_t;
struct qemu_plugin_tb;
struct qemu_plugin_insn;
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, qemu_plugin_tb* tb);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void* userdata);
void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
std::size_t qemu_plugin_tb_n_insns(const qemu_plugin_tb* tb);
qemu_plugin_insn* qemu_plugin_tb_get_insn(const qemu_plugin_tb* tb, std::size_t idx);
std::uint64_t qemu_plugin_insn_vaddr(const qemu_plugin_insn* insn);
char* qemu_plugin_insn_disas(const qemu_plugin_insn* insn);
void qemu_plugin_register_vcpu_insn_exec_inline(qemu_plugin_insn* insn, qemu_plugin_op op, void* ptr,
                                                std::uint64_t imm);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void* userdata);

// The plugin's own: its API version, and its entry point.
__attribute__((visibility("default"))) extern const int qemu_plugin_version;
const int qemu_plugin_version = 1;
__attribute__((visibility("default"))) int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* info, int argc,
                                                               char** argv);
}

namespace {

// Thumb instructions lie on halfword addresses; the image's code is in its first MiB.
constexpr std::uint64_t kSlots = (1u << 20) / 2;
// Plain arrays: nothing to destroy before qemu calls on_exit from its own exit handler.
std::uint64_t counts[kSlots];
char* disassembly[kSlots];
const char* out_path = "insn_profile.txt";

void on_translation(qemu_plugin_id_t, qemu_plugin_tb* tb) {
  const std::size_t n = qemu_plugin_tb_n_insns(tb);
  for (std::size_t i = 0; i < n; ++i) {
    qemu_plugin_insn* insn = qemu_plugin_tb_get_insn(tb, i);
    const std::uint64_t slot = qemu_plugin_insn_vaddr(insn) / 2;
    if (slot >= kSlots) continue;
    if (disassembly[slot] == nullptr) disassembly[slot] = qemu_plugin_insn_disas(insn);
    qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &counts[slot], 1);
  }
}

void on_exit(qemu_plugin_id_t, void*) {
  std::FILE* f = std::fopen(out_path, "w");
  if (f == nullptr) return;
  for (std::uint64_t s = 0; s < kSlots; ++s) {
    if (counts[s] != 0)
      std::fprintf(f, "%" PRIx64 " %" PRIu64 " %s\n", s * 2, counts[s], disassembly[s] ? disassembly[s] : "?");
  }
  std::fclose(f);
}

}  // namespace

int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t*, int argc, char** argv) {
  for (int i = 0; i < argc; ++i)
    if (std::strncmp(argv[i], "out=", 4) == 0) out_path = argv[i] + 4;
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_translation);
  qemu_plugin_register_atexit_cb(id, on_exit, nullptr);
  return 0;
}

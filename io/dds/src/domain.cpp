#include "derail/dds/domain.hpp"

#include <dds/dds.h>
#include <dds/ddsrt/log.h>

#include <chrono>
#include <cstring>
#include <mutex>
#include <thread>
#include <utility>

#include "derail/dds/domain_config.hpp"

namespace derail::dds {
namespace {

// Cyclone's error messages while a domain opens (its reasons for refusing an identity or a
// permissions file), through the process-wide log sink. One open at a time; the text lives in
// static storage, so a late callback from a Cyclone thread never sees a dead buffer. Cyclone
// still writes the same messages to the domain's tracing output (stderr in our configurations).
class CycloneErrorCapture {
 public:
  CycloneErrorCapture() : lock_(mutex()) {
    {
      const std::lock_guard<std::mutex> text_lock(text_mutex());
      text().clear();
    }
    dds_set_log_sink(&CycloneErrorCapture::sink, nullptr);
  }
  ~CycloneErrorCapture() { dds_set_log_sink(nullptr, nullptr); }  // back to Cyclone's default
  CycloneErrorCapture(const CycloneErrorCapture&) = delete;
  CycloneErrorCapture& operator=(const CycloneErrorCapture&) = delete;

  // NOLINTNEXTLINE(readability-convert-member-functions-to-static): only while this capture is installed
  std::string messages() const {
    const std::lock_guard<std::mutex> text_lock(text_mutex());
    return text();
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static std::mutex& text_mutex() {
    static std::mutex m;
    return m;
  }
  static std::string& text() {
    static std::string t;
    return t;
  }
  static void sink(void*, const dds_log_data_t* data) {
    if (data == nullptr || data->message == nullptr || (data->priority & DDS_LC_ERROR) == 0) return;
    std::string_view message(data->message, data->size);
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.remove_suffix(1);
    const std::lock_guard<std::mutex> text_lock(text_mutex());
    if (text().size() > 2000) return;  // the first messages are the reason; enough of them
    if (!text().empty()) text() += "; ";
    text() += message;
  }

  std::unique_lock<std::mutex> lock_;
};

bool has_property(const dds_qos_t* qos, const char* name) {
  char* value = nullptr;
  const bool found = dds_qget_prop(qos, name, &value);
  if (value != nullptr) dds_free(value);
  return found;
}

// Whether Cyclone merged the three security plugins' properties into this participant: read
// back from its own DCPSParticipant builtin-topic sample (the participant's effective QoS;
// dds_get_qos returns only what the caller set). The sample of a local participant is there at
// once; 200 ms bounds the wait. Not found = not secured (a "required" check then refuses).
bool participant_runs_security(dds_entity_t participant) {
  dds_guid_t guid;
  if (dds_get_guid(participant, &guid) != DDS_RETCODE_OK) return false;
  const dds_entity_t reader = dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr);
  if (reader <= 0) return false;
  constexpr std::size_t kBatch = 8;
  bool found = false;
  bool secured = false;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
  while (!found && std::chrono::steady_clock::now() < give_up) {
    void* samples[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_read(reader, samples, infos, kBatch, kBatch);
    for (dds_return_t i = 0; i < n; ++i) {
      const auto* p = static_cast<const dds_builtintopic_participant_t*>(samples[i]);
      if (!infos[i].valid_data || std::memcmp(&p->key, &guid, sizeof guid) != 0) continue;
      found = true;
      secured = p->qos != nullptr && has_property(p->qos, "dds.sec.auth.identity_ca") &&
                has_property(p->qos, "dds.sec.access.governance") &&
                has_property(p->qos, "dds.sec.access.permissions") &&
                has_property(p->qos, "dds.sec.crypto.library.path");
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    if (!found) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  dds_delete(reader);
  return secured;
}

}  // namespace

DdsStatus Domain::fail(DdsStatus status, const std::string& why) {
  error_ = std::string(to_string(status));
  if (!why.empty()) error_ += ": " + why;
  return status;
}

DdsStatus Domain::open(std::uint32_t domain_id, std::string_view config_xml) {
  close();
  error_.clear();
  // Empty would mean "Cyclone defaults"; a domain id out of range is refused by Cyclone.
  if (config_xml.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    return fail(DdsStatus::config_file_empty, "empty configuration (Cyclone would use its defaults)");
  }
  config_xml_.assign(config_xml);
  const CycloneErrorCapture capture;
  const dds_entity_t handle = dds_create_domain(domain_id, config_xml_.c_str());
  if (handle == DDS_RETCODE_PRECONDITION_NOT_MET) {
    return fail(DdsStatus::domain_already_exists, "this process already has domain " + std::to_string(domain_id));
  }
  if (handle <= 0) return fail(DdsStatus::domain_create_failed, capture.messages());
  // The probe: security (if configured) is loaded and checked with the first participant.
  const dds_entity_t probe = dds_create_participant(domain_id, nullptr, nullptr);
  if (probe <= 0) {
    dds_delete(handle);
    std::string why = "its first participant was refused";
    if (const std::string m = capture.messages(); !m.empty()) why += " (" + m + ")";
    return fail(DdsStatus::domain_create_failed, why);
  }
  security_enabled_ = participant_runs_security(probe);
  // Kept, not deleted: the first Participant opened here adopts it. (A participant deleted
  // right after its creation made peers starting at the same time miss this process's next
  // participants: Cyclone 0.10, unicast discovery; seen in about half of such starts.)
  spare_participant_.put(probe);
  handle_.reset(handle);
  domain_id_ = domain_id;
  return DdsStatus::ok;
}

DdsStatus Domain::open_from_file(std::uint32_t domain_id, const std::string& path, std::string& error) {
  DomainConfigFile file = read_domain_config_file(path);
  if (file.status != DdsStatus::ok) {
    error = std::move(file.error);
    error_ = error;
    return file.status;
  }
  const DdsStatus status = open(domain_id, file.xml);
  if (status != DdsStatus::ok) {
    error = "DDS config file '" + path + "': " + error_ + " for domain " + std::to_string(domain_id) +
            " (Cyclone's reason is on stderr)";
    error_ = error;
  }
  return status;
}

std::int32_t Domain::adopt_first_participant() const { return spare_participant_.take(); }

void Domain::close() {
  handle_.reset();  // with every participant, the unadopted probe too
  spare_participant_.put(0);
  security_enabled_ = false;
}

}  // namespace derail::dds

# As derail::MonitorHealth (CAN 0x230 and what does not fit in 8 bytes), 1 Hz. Counts since start.

uint8 FAULT_NONE = 0
uint8 FAULT_CURVING_MAP_REJECTED = 1
uint8 FAULT_CONFIGURATION_REJECTED = 2
uint8 FAULT_CHANNEL_DISAGREEMENT = 3
uint8 FAULT_TICK_DEADLINE_MISSED = 4

uint32 sequence_number
int64 time_ns  # monitor's CLOCK_MONOTONIC (or virtual) time
uint32 overruns
uint32 cycle_p50_us
uint32 cycle_p99_us
uint32 cycle_max_us
uint32 rejected_frames
uint32 dds_input_lost  # deadline missed + writers lost on DDS inputs
uint8 fault  # MH_Fault, one of FAULT_*

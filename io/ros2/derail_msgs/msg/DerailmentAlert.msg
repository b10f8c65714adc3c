# As derail::DerailmentAlert (CAN 0x220), on every level change and at 10 Hz.

uint8 LEVEL_NORMAL = 0
uint8 LEVEL_CAUTION = 1
uint8 LEVEL_WARNING = 2
uint8 LEVEL_CRITICAL = 3

uint8 REASON_DQ_NOW = 0
uint8 REASON_DQ_PREDICTED_AHEAD = 1
uint8 REASON_WHEEL_LIFT = 2
uint8 REASON_INPUTS_LOST = 3
uint8 REASON_WHEEL_UNLOADING = 4
uint8 REASON_TRACK_SHIFT_FORCE = 5
uint8 REASON_MODEL_FAULT = 6
uint8 REASON_CHANNEL_DISAGREEMENT = 7

uint8 SAFE_SPEED_CURRENT_SPEED = 0
uint8 SAFE_SPEED_UNDER_TRAIN = 1
uint8 SAFE_SPEED_TRANSITION = 2
uint8 SAFE_SPEED_AHEAD = 3

uint8 NO_WHEEL = 15

uint32 sequence_number
int64 time_ns
uint8 level  # one of LEVEL_*
float64 dq
uint8 wheel  # NO_WHEEL = none
uint8 reason  # one of REASON_*
float64 time_to_limit_s  # negative = none
float64 safe_speed_kmh  # the driver advisory
uint8 safe_speed_source  # one of SAFE_SPEED_*: which geometry limits the safe speed

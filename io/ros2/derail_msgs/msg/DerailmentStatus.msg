# As derail::DerailmentStatus (CAN 0x210..0x215 every tick, with the limits of the latest 0x231
# and the track quality class of the latest 0x232).

uint8 LEVEL_NORMAL = 0
uint8 LEVEL_CAUTION = 1
uint8 LEVEL_WARNING = 2
uint8 LEVEL_CRITICAL = 3

uint8 NO_WHEEL = 15

uint32 sequence_number  # tick count of the monitor
int64 time_ns  # monitor's CLOCK_MONOTONIC (or virtual) time of the tick
uint8 level  # one of LEVEL_*
float64 dq_max  # highest processed Y/Q over all wheels
uint8 wheel  # wheel of dq_max: 2*(wheelset-1) + side (0 left, 1 right), NO_WHEEL = none
uint16 flags  # DS_Flags bits
float64 dq_limit  # the Y/Q limit in force
float64[8] dq  # processed Y/Q per wheel, by wheel index
float64[4] sum_y_kn  # sum of lateral forces per axle 1..4, kN

uint8 criteria_exceeded  # CA_Exceeded: bit n = criterion n exceeded
float64 wheel_dq_2m  # EN 14363 (Y/Q) 2 m mean
float64 wheel_dq_sustained  # Japanese: Y/Q sustained over the duration
float64 wheel_lv_5ft  # FRA single-wheel L/V over 5 ft
float64 truck_side_lv_5ft  # FRA truck-side L/V over 5 ft
float64 track_shift_kn  # EN 14363 |(Sum Y) 2 m|, kN
float64 axle_lateral_ratio  # FRA net axle lateral force / static axle load over 5 ft
float64 wheel_unloading_5ft  # FRA unloading over 5 ft
float64 weinstock_sum  # Weinstock Sum |L/V| over 5 ft
float64 unloading_max  # largest unloading of the tick

float64 caution_dq  # CAN 0x231, the latest received (0 before the first)
float64 warning_dq
float64 critical_dq
float64 wheel_nadal_limit
float64 weinstock_limit
float64 track_shift_limit_kn

uint8 track_quality  # QF_Class: the code of the class in force
bool track_quality_from_bus  # false the configured class, true the last received
bool track_quality_not_held  # the envelope is looked up
uint32 track_quality_not_held_frames  # saturates at 65535, as on CAN

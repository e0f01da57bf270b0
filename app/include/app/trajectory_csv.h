// The trajectory CSV that `skylit trajectory sample` prints and `skylit listen` records:
// one header and one row writer, so that a live recording and a resampled file have the
// same columns and number formats, and both load back through the skylit CSV loader
// (docs/trajectories.md). Columns: t_utc (ISO 8601, microseconds), lat_deg, lon_deg (9
// decimals, 0.1 mm), h_m (mm), heading_deg, pitch_deg, roll_deg (1e-6 deg), qw..qz
// (ecefFromBody, 1e-9), ecef_x..z (mm). A missing state is a row with only its time; a
// state without attitude leaves the seven attitude cells empty.
#pragma once

#include <cstdio>
#include <optional>
#include <string_view>

#include "sim/time.h"
#include "sim/trajectory_interp.h"

namespace skylit::app {

inline constexpr const char* kTrajectoryCsvHeader =
    "t_utc,lat_deg,lon_deg,h_m,heading_deg,pitch_deg,roll_deg,qw,qx,qy,qz,ecef_x,ecef_y,ecef_z\n";
// The same columns and three more for a CIGI recording: the entity (the loader's object
// id), the host frame number and the entity type.
inline constexpr const char* kTrajectoryCsvCigiHeader =
    "t_utc,lat_deg,lon_deg,h_m,heading_deg,pitch_deg,roll_deg,qw,qx,qy,qz,ecef_x,ecef_y,ecef_z,entity_id,host_frame,"
    "entity_type\n";

// `tail` is appended to the row before its newline: the cells of extra columns, each with
// its leading comma (`skylit listen cigi:` adds entity_id, host_frame, entity_type).
void writeTrajectoryCsvRow(std::FILE* out, const sim::Instant& t, const std::optional<sim::TrajectoryState>& state,
                           std::string_view tail = {});

}  // namespace skylit::app

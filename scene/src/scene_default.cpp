// The scene the main job runs when no file is given: config/default.toml, with model paths
// relative to the repository root (the caller passes the root or the install's data folder
// as the base directory). Kept as text, not as a SceneConfig built in code, so that it goes
// through the same checks as a file; tests/scene/test_scene_file.cpp holds it equal to
// config/default.toml.
#include "scene/scene_file.h"

namespace skylit::scene {

const char* embeddedDefaultScene() {
    return R"toml(# The main job, built in (scene::embeddedDefaultScene()): config/default.toml with model
# paths relative to the repository root. A test holds the two equal.

[origin]
lat_deg = 47.0
lon_deg = 8.0
height_m = 450.0

[time]
start_utc = 2024-06-21T08:00:00Z
rate = 1.0
step_hz = 120.0

[sun]
enabled = true
colour = [1.0, 0.96, 0.9]
intensity = 1.0

[ground]
colour = [0.30, 0.36, 0.24]
height_m = 450.0
half_size_m = 100000.0

[sky]
day = [0.45, 0.62, 0.85]
twilight = [0.55, 0.40, 0.35]
night = [0.02, 0.02, 0.05]

[materials.livery]
colour = [0.85, 0.86, 0.88]
ambient = 0.15
diffuse = 0.7
specular = 0.6
shininess = 48.0
highlight_threshold = 0.9

[materials.tail]
colour = [0.70, 0.12, 0.10]
shininess = 32.0

# The aircraft the camera follows.
[[objects]]
name = "lead"
model = "models/airliner.obj"
material = "livery"
motion = { type = "circle", centre_lat_deg = 47.0, centre_lon_deg = 8.0, altitude_m = 1500.0, radius_m = 3000.0, speed_mps = 120.0 }

# 60 aircraft in trail ahead of the lead on its own circle, 2 degrees (105 m) apart and
# stepping up 2 m each from 60 m below it: the chase camera sees the stream curve away.
# They keep their distance from the camera (105 m to 6 km), so they fly the airliner's
# first LOD level (864 triangles, 0.05 m off the full mesh: under a pixel from 105 m).
[[objects]]
name = "ring"
model = "models/airliner-864.obj"
material = "livery"
count = 60
offset_step_enu_m = [0.0, 0.0, 2.0]
phase_step_deg = 2.0
motion = { type = "circle", centre_lat_deg = 47.0, centre_lon_deg = 8.0, altitude_m = 1440.0, radius_m = 3000.0, speed_mps = 120.0, phase_deg = 2.0 }

# 24 aircraft on a figure-eight south of the origin.
[[objects]]
name = "eights"
model = "models/airliner.obj"
material = "tail"
count = 24
motion = { type = "figure-eight", centre_lat_deg = 46.96, centre_lon_deg = 8.0, altitude_m = 900.0, radius_m = 1500.0, speed_mps = 90.0 }

# 16 aircraft on parallel eastbound lines 200 m apart.
[[objects]]
name = "stream"
model = "models/airliner.obj"
material = "livery"
count = 16
offset_step_enu_m = [0.0, 200.0, 0.0]
phase_step_deg = 7.0
motion = { type = "line", centre_lat_deg = 47.02, centre_lon_deg = 8.0, altitude_m = 2000.0, heading_deg = 90.0, length_m = 20000.0, speed_mps = 140.0 }

# 10 aircraft parked in a row on the ground.
[[objects]]
name = "parked"
model = "models/airliner.obj"
material = "tail"
count = 10
offset_step_enu_m = [45.0, 0.0, 0.0]
motion = { type = "static", lat_deg = 47.005, lon_deg = 7.995, height_m = 454.0, heading_deg = 0.0 }

[camera]
mode = "chase"
target = "lead"
fov_deg = 40.0
near_m = 0.5

[camera.chase]
distance_m = 70.0
height_m = 15.0
time_constant_s = 0.5

[camera.orbit]
azimuth_deg = 225.0
elevation_deg = 15.0
distance_m = 90.0

[output]
width = 1280
height = 720
frames = 600
frame_rate_hz = 60.0

[budget]
frame_ms = 16.7
)toml";
}

}  // namespace skylit::scene

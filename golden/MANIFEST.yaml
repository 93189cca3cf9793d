# Golden logs: written by `terrace golden update` (only those whose log hash changed). The same build fingerprint, or an identical hash, is compared bit for bit; across fingerprints `terrace verify` replays the golden through the other build within replay_tolerances; tolerances are for `verify --mode tolerance` on closed-loop logs. duration: the golden covers the scenario's first duration seconds. digest_only: channels the golden keeps as the checkpoints' per-window digests, not bytes (compared bit for bit, not replayable: `terrace golden materialize NAME` re-records the full log from the scenario, seed and commit). commit: the build that made the golden (dirty_diff: the hash of its uncommitted diff).
format: 1
goldens:
  - scenario: scenarios/stand.yaml
    log: stand.mcap
    seed: 1
    hash: "905a263d04ad16eb54385a7eecfb4e9b"
    messages: 24601
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "not loaded"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/stand_slope15.yaml
    log: stand_slope15.mcap
    seed: 2
    hash: "77af3f3709345621472d94a24b81366a"
    messages: 21001
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "not loaded"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/drop_settle.yaml
    log: drop_settle.mcap
    seed: 3
    hash: "e27759117ebeef2f6352c9f3249506de"
    messages: 8415
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "not loaded"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/trot_in_place.yaml
    log: trot_in_place.mcap
    seed: 11
    duration: 5
    hash: "6f807c3f75be1c4ba5a8fa2f287b09e2"
    messages: 20062
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "not loaded"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/trot_flat.yaml
    log: trot_flat.mcap
    seed: 12
    duration: 5
    hash: "73ec4f3694b51d767b795d3366a6483a"
    messages: 20064
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "not loaded"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/turn_in_place.yaml
    log: turn_in_place.mcap
    seed: 13
    duration: 5
    hash: "a8f5781b934d6ba45311bb14af276140"
    messages: 20063
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "not loaded"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/velocity_steps.yaml
    log: velocity_steps.mcap
    seed: 14
    hash: "f3c2d77288cd5f8c9bdc67da554f9789"
    messages: 20065
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "not loaded"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/push_recovery.yaml
    log: push_recovery.mcap
    seed: 15
    duration: 5
    hash: "6bdb02123f9fe78133156bf7898e3772"
    messages: 20064
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "not loaded"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/perceive_step.yaml
    log: perceive_step.mcap
    seed: 21
    duration: 1
    hash: "2b7452f44ef1499c804d525daeec1a51"
    messages: 4087
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/perceive_slope.yaml
    log: perceive_slope.mcap
    seed: 22
    duration: 1
    hash: "ae62192311ac65dcbf41c323505bd978"
    messages: 4087
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/perceive_gap.yaml
    log: perceive_gap.mcap
    seed: 23
    duration: 1
    hash: "c709cc825d014523492ff046891c3a38"
    messages: 4087
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/courses/stairs_10.yaml
    log: stairs_10.mcap
    seed: 101
    hash: "b4d6f9a5bceb8422fdfeb1fd94e7d616"
    messages: 65907
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/courses/gap_25.yaml
    log: gap_25.mcap
    seed: 104
    hash: "dc1a4dd77b6549182ff23c2a0bc31a5d"
    messages: 49415
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/courses/stepping_stones.yaml
    log: stepping_stones.mcap
    seed: 105
    hash: "cd5f7d02dcc4b52a6c2c88756ff86dae"
    messages: 57658
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/camera_dropout.yaml
    log: fault_camera_dropout.mcap
    seed: 301
    duration: 3.5
    hash: "811ebc7e44f361a2369bc1cec7a19ba3"
    messages: 14343
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/contact_false.yaml
    log: fault_contact_false.mcap
    seed: 313
    duration: 3.5
    hash: "eab7e33842b923c3af7de8aa6b134fd7"
    messages: 14036
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/contact_missing.yaml
    log: fault_contact_missing.mcap
    seed: 314
    duration: 3.5
    hash: "c5fcb2ec2316bd42a6ab08243408bd97"
    messages: 14036
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/cpu_load.yaml
    log: fault_cpu_load.mcap
    seed: 319
    duration: 3.5
    hash: "c8b61f86dbcc63d5e2aafbee2f897720"
    messages: 12955
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/dead_joint.yaml
    log: fault_dead_joint.mcap
    seed: 323
    duration: 3.5
    hash: "ae9aeabf3e071d628175f5f099ca9c2c"
    messages: 14292
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/depth_noise.yaml
    log: fault_depth_noise.mcap
    seed: 302
    duration: 3.5
    hash: "5957f109722f5c8495d5ca5a42548992"
    messages: 14389
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/encoder_noise.yaml
    log: fault_encoder_noise.mcap
    seed: 311
    duration: 3.5
    hash: "3add7b5f7f1f492e2af5ebc765ba63e9"
    messages: 14036
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/encoder_stuck.yaml
    log: fault_encoder_stuck.mcap
    seed: 312
    duration: 3.5
    hash: "f48c842575401b2e3b857263ab00acd8"
    messages: 14036
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/estimator_drift.yaml
    log: fault_estimator_drift.mcap
    seed: 315
    duration: 3.5
    hash: "b88166e3fd63a6d9b9bc75a57cb52629"
    messages: 14036
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/friction_change.yaml
    log: fault_friction_change.mcap
    seed: 324
    duration: 3.5
    hash: "9da9977903a86a30b660eafd608177eb"
    messages: 14036
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/imu_bias.yaml
    log: fault_imu_bias.mcap
    seed: 308
    duration: 3.5
    hash: "a4d0932afd5fe5d150b3986fb8b66567"
    messages: 14037
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/imu_drift.yaml
    log: fault_imu_drift.mcap
    seed: 309
    duration: 3.5
    hash: "6383ebe2dbc87c03a8ffb87ead8d8eb8"
    messages: 14036
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/imu_noise.yaml
    log: fault_imu_noise.mcap
    seed: 310
    duration: 3.5
    hash: "956a34b2b33678f988170cb5b1ac48c8"
    messages: 14036
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/motion_blur.yaml
    log: fault_motion_blur.mcap
    seed: 304
    duration: 3.5
    hash: "116d41ccc5feee312e5e1310b0e97255"
    messages: 14389
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/mpc_nonconvergence.yaml
    log: fault_mpc_nonconvergence.mcap
    seed: 318
    duration: 3.5
    hash: "3a2f92407340c5d568ffe075b72fd86d"
    messages: 14039
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/mpc_overrun.yaml
    log: fault_mpc_overrun.mcap
    seed: 316
    duration: 3.5
    hash: "154f942f9a64e877db95dae288d9cadf"
    messages: 14038
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/mpc_skip.yaml
    log: fault_mpc_skip.mcap
    seed: 317
    duration: 3.5
    hash: "648b21a2550b95b8c3160fc3aeb42d5d"
    messages: 13947
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/payload.yaml
    log: fault_payload.mcap
    seed: 325
    duration: 3.5
    hash: "f7f88f7d19a0c46329b15e77e04f86db"
    messages: 14037
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/perception_overrun.yaml
    log: fault_perception_overrun.mcap
    seed: 307
    duration: 3.5
    hash: "3f64f310c271532ffec1f8fb80622c85"
    messages: 14390
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/push.yaml
    log: fault_push.mcap
    seed: 300
    duration: 3.5
    hash: "362b9b17541e49ac4a7740464bcf1184"
    messages: 14036
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/release_jitter.yaml
    log: fault_release_jitter.mcap
    seed: 320
    duration: 3.5
    hash: "cf708cc3405901e176d09dc5de525bef"
    messages: 14036
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/sensor_delay.yaml
    log: fault_sensor_delay.mcap
    seed: 306
    duration: 3.5
    hash: "2eaac05753b5112e90826a68e538d484"
    messages: 14389
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/stale_image.yaml
    log: fault_stale_image.mcap
    seed: 305
    duration: 3.5
    hash: "879fe19abb88b29335badc294dea6eb0"
    messages: 14391
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/sunlight_holes.yaml
    log: fault_sunlight_holes.mcap
    seed: 303
    duration: 3.5
    hash: "7f9363ba88ff705103f31ce5c0ff700a"
    messages: 14389
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/torque_limit.yaml
    log: fault_torque_limit.mcap
    seed: 321
    duration: 3.5
    hash: "a4b756d71a4cb3038d7bbef3e51c5dc0"
    messages: 14036
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/weak_joint.yaml
    log: fault_weak_joint.mcap
    seed: 322
    duration: 3.5
    hash: "547e6a119ff55a6bcb063bc088b2b8a1"
    messages: 14090
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001
  - scenario: scenarios/faults/map_frame_jump.yaml
    log: fault_map_frame_jump.mcap
    seed: 326
    duration: 3.5
    hash: "d561a051693234e3c8a1b6aaae210fe9"
    messages: 14424
    reason: "log format 2: the hash chain is recomputed from what a log holds (per-window, per-channel digests in every checkpoint, 100 ms windows); every golden is thinned to the supervisor, command, safety and fault channels (the rest kept as checkpoint digests; terrace golden materialize re-records the full log), so a regeneration adds little to the history"
    commit: 6bc4a516b84e36ccebfd005554fa1a8339e9afe6
    digest_only: [/engine/*, /sensors/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /perception/*, /sim/*, /localization/*]
    platform:
      compiler: "GNU 12.2.0"
      build_type: "Release"
      cxx_flags: "-O3 -DNDEBUG -ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter"
      arch: "x86_64"
      ode: "0.16.2"
      eigen: "3.4.0"
      opencv: "4.6.0"
      ceres: "2.1.0"
      sundials: "6.4.1"
      mesa: "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2 avx512f"
    tolerances:
      default: 1e-06
      /control/joint_command: 0.01
      /estimation/state: 0.0001
      /mpc/policy: 0.01
      /mpc/status: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
    replay_tolerances:
      default: 1e-06
      /control/joint_command: 0.0001
      /mpc/policy: 0.001
      /mpc/status: 0.001

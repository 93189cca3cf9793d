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
    hash: "5f71c1f431a42c871f437e9c2102313c"
    messages: 20062
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "782737a5f952f78e30ded1e7514c150a"
    messages: 20064
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "639920887966ad9872fc35896a9551c2"
    messages: 20063
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "b408c58157dcbe62851f81b2bcbdcbcf"
    messages: 20065
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "74eedec6adea27b713167156079ffcad"
    messages: 20064
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "f9451bb57b0795be1f52bd20f785e41f"
    messages: 4087
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "bb722385cbbabe159aab862b77b02384"
    messages: 4087
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "ee90e3e52e6fdbdf102643219e2df78f"
    messages: 4087
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "12e21298f258354df83e29bd3e89778f"
    messages: 65907
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "d54d16cfff17e89336f75f953ffa91d3"
    messages: 49415
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "a6c38908688e5a5e82acecb1e82dd40a"
    messages: 57658
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "d6b9cb22f8fe881912a78eba8ad4636f"
    messages: 14343
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "37f39c0c3484ef7211ff56069a8fd42c"
    messages: 14036
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "a79015bdcf16c82f431771cb03b5c120"
    messages: 14036
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "0a903a8776b44e29dca5ac97b43a7aef"
    messages: 12955
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "bf532cda611ddc558e53c17edee6e34d"
    messages: 14277
    reason: "actuator_fault (issue 29): the supervisor reports the dead / weak drive and limits the speed to 0.2 m/s"
    commit: 661b706e49abb76dc44545cafdd88f4844f303de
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
  - scenario: scenarios/faults/depth_noise.yaml
    log: fault_depth_noise.mcap
    seed: 302
    duration: 3.5
    hash: "ccf493d2f19344184bc7bb9a164e2d8d"
    messages: 14389
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "64cfea1c748ce8ccd3aeac2ea92f329c"
    messages: 14036
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "6ed530cd861629f178aa2c2b7c51a33a"
    messages: 14036
    reason: "encoder_frozen (issue 29): the supervisor reports the frozen LF_KFE encoder and limits the speed to 0.2 m/s"
    commit: c70740c81d50870649df64b958936bcbf915f115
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
  - scenario: scenarios/faults/estimator_drift.yaml
    log: fault_estimator_drift.mcap
    seed: 315
    duration: 3.5
    hash: "c2ac29aafce034758a658935d9bc81c2"
    messages: 14036
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "984269a08f67de07985fa7e21a1ff1af"
    messages: 14036
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "7ed4af2e41375c94a694baa7232cee42"
    messages: 14037
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "894c9406e0ab357e274d8de98fad5ab7"
    messages: 14036
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "8b4c6b91a8204cddf6dc818e67a71564"
    messages: 14036
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "7d8dea149490cc02ad2766e7c3587c75"
    messages: 14389
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "b5ad3a7c43e505d512f339366be9450d"
    messages: 14049
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "9074bbf42d19b5f2847166ae8ded2b39"
    messages: 14038
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "081e6cf1811bca4b0a000906ab904d3b"
    messages: 13947
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "e11de53e32196e4223bc78e003257425"
    messages: 14037
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "ded5f2fa21a53b2cf24a77130a965b4d"
    messages: 14390
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "bc8533323f8e479ba2ec8eb4d46724f7"
    messages: 14036
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "2df0881dcedfc6a091a33f8d422ad4af"
    messages: 14036
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "7752505ba5285e91734ed9c2e6eceba9"
    messages: 14389
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "d68ea15484f7f9c4f0b25bbbdab47591"
    messages: 14391
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "41cef43dba539e6601ce3f989e7e9a6f"
    messages: 14389
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "1a99e9f5d991b14116f195a6f6991a5d"
    messages: 14036
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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
    hash: "1dd579ac2f455f968c29bc694d39203c"
    messages: 14114
    reason: "actuator_fault (issue 29): the supervisor reports the dead / weak drive and limits the speed to 0.2 m/s"
    commit: 661b706e49abb76dc44545cafdd88f4844f303de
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
  - scenario: scenarios/faults/map_frame_jump.yaml
    log: fault_map_frame_jump.mcap
    seed: 326
    duration: 3.5
    hash: "25d9601b7f6a2cb8ca31bf41548f4f41"
    messages: 14424
    reason: "WbcDiagnostics.policy_t0 and SupervisorState.tracked_policy_age_s (the supervisor judges a policy's expiry by the one the motion tracker holds, issue 29): every MPC golden's /control/wbc_status digests and /supervisor/state bytes change; fault_mpc_nonconvergence's behaviour changes (the solve is cut short, the shifted previous plan published)"
    commit: 785aa6533d9bc51bab304264d8a4d669bf0f2dec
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

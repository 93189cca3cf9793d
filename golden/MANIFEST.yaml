# Golden logs: written by `terrace golden update` (only those whose log hash changed). The same build fingerprint, or an identical hash, is compared bit for bit; across fingerprints `terrace verify` replays the golden through the other build within replay_tolerances; tolerances are for `verify --mode tolerance` on closed-loop logs. duration: the golden covers the scenario's first duration seconds. digest_only: channels the golden keeps as per-window digests, not bytes (a thinned golden: compared bit for bit, not replayable).
format: 1
goldens:
  - scenario: scenarios/stand.yaml
    log: stand.mcap
    seed: 1
    hash: "8598cf996ebdbd96c50df58a0ab4a605"
    messages: 24601
    reason: "issue 8: small, portable goldens — IMU attitude noise drawn x, y, z in sequence (gcc and clang drew it in opposite orders); policy head of 4 nodes (45 ms, the MRT's reach); joint-command gains only when they change; depth images 16UC1 millimetres; the MPC goldens cover their scenario's first 5 s; velocity_steps shortened to 5 s and push_recovery's push moved to 3.0 s; the fingerprint records the Mesa loaded at run time and OpenCV's dispatch level; the log's result carries the closed-loop verdict"
    commit: 1139949b29e6fbb340158b20605654a6bff62f83-dirty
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
    hash: "dbe839f5120ea387e733ed76892bb816"
    messages: 21001
    reason: "issue 8: small, portable goldens — IMU attitude noise drawn x, y, z in sequence (gcc and clang drew it in opposite orders); policy head of 4 nodes (45 ms, the MRT's reach); joint-command gains only when they change; depth images 16UC1 millimetres; the MPC goldens cover their scenario's first 5 s; velocity_steps shortened to 5 s and push_recovery's push moved to 3.0 s; the fingerprint records the Mesa loaded at run time and OpenCV's dispatch level; the log's result carries the closed-loop verdict"
    commit: 1139949b29e6fbb340158b20605654a6bff62f83-dirty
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
    hash: "3324d776a2a284a250c474bedb9c0eb0"
    messages: 8401
    reason: "issue 8: small, portable goldens — IMU attitude noise drawn x, y, z in sequence (gcc and clang drew it in opposite orders); policy head of 4 nodes (45 ms, the MRT's reach); joint-command gains only when they change; depth images 16UC1 millimetres; the MPC goldens cover their scenario's first 5 s; velocity_steps shortened to 5 s and push_recovery's push moved to 3.0 s; the fingerprint records the Mesa loaded at run time and OpenCV's dispatch level; the log's result carries the closed-loop verdict"
    commit: 1139949b29e6fbb340158b20605654a6bff62f83-dirty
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
    hash: "d8083c9f61d4bf3fa228c16414a75c6a"
    messages: 17963
    reason: "issue 10 (speed): the SQP evaluates each leg's points once per stage for every term and equality, models point costs in the points' coordinates and folds them once per leg, and projects the equalities leg by leg (the same problem, different rounding); the mode schedule is a ContactSchedule (touch-down as scheduled by default)"
    commit: fae460e4daf238bf03ba47f9e4a9ad6430c4ca56-dirty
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
    hash: "6e97af746ce188a45a09c63f2666f67f"
    messages: 17964
    reason: "issue 10: integral action on the commanded twist (TrackingIntegral: heading-frame velocity and yaw-rate errors integrated, bounded, held on uneven terrain; /mpc/status.tracking_lead), the COM's reference velocity v + ω × r_com (the command is the trunk's twist)"
    commit: 56af2e23228a6638dce60c0156e9eca4d2671e07-dirty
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
    hash: "8fd84a91b6d3a065afbefa4d7fa4676c"
    messages: 17964
    reason: "issue 10: integral action on the commanded twist (TrackingIntegral: heading-frame velocity and yaw-rate errors integrated, bounded, held on uneven terrain; /mpc/status.tracking_lead), the COM's reference velocity v + ω × r_com (the command is the trunk's twist)"
    commit: 56af2e23228a6638dce60c0156e9eca4d2671e07-dirty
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
    hash: "0ad0c3324d3429dd429c57f43a68e8ea"
    messages: 17965
    reason: "issue 10: integral action on the commanded twist (TrackingIntegral: heading-frame velocity and yaw-rate errors integrated, bounded, held on uneven terrain; /mpc/status.tracking_lead), the COM's reference velocity v + ω × r_com (the command is the trunk's twist)"
    commit: 56af2e23228a6638dce60c0156e9eca4d2671e07-dirty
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
    hash: "41d1d5671be7877186c4a0eafce963bb"
    messages: 17965
    reason: "issue 10 (speed): the SQP evaluates each leg's points once per stage for every term and equality, models point costs in the points' coordinates and folds them once per leg, and projects the equalities leg by leg (the same problem, different rounding); the mode schedule is a ContactSchedule (touch-down as scheduled by default)"
    commit: fae460e4daf238bf03ba47f9e4a9ad6430c4ca56-dirty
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
    hash: "fba1a35ff85dc09c707fa6424a97ba9d"
    messages: 3668
    reason: "issue 10: foothold polygons seeded near the robot (depth capped at 2 cm of room beyond the inset, then the nearest 0.5 m band around the robot, the deepest in it): a tread's polygons were all off to one side"
    commit: 6518b82650f51afc067dac5e4fd7be6a25baab0f-dirty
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
      cpu_vector_features: "sse4.2 avx avx2 fma"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2"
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
    hash: "3225820479c00d8b6b950274b1f3d649"
    messages: 3668
    reason: "issue 10: foothold polygons seeded near the robot (depth capped at 2 cm of room beyond the inset, then the nearest 0.5 m band around the robot, the deepest in it): a tread's polygons were all off to one side"
    commit: 6518b82650f51afc067dac5e4fd7be6a25baab0f-dirty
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
      cpu_vector_features: "sse4.2 avx avx2 fma"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2"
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
    hash: "3151c0a9ea8af0f1b2e3f91abef631e5"
    messages: 3668
    reason: "issue 10: foothold polygons seeded near the robot (depth capped at 2 cm of room beyond the inset, then the nearest 0.5 m band around the robot, the deepest in it): a tread's polygons were all off to one side"
    commit: 6518b82650f51afc067dac5e4fd7be6a25baab0f-dirty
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
      cpu_vector_features: "sse4.2 avx avx2 fma"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2"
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
    hash: "a479cde9bbd6485a98ba29e0978b7d6e"
    messages: 59180
    reason: "issue 10: foothold polygons seeded near the robot (depth capped at 2 cm of room beyond the inset, then the nearest 0.5 m band around the robot, the deepest in it): a tread's polygons were all off to one side"
    commit: 6518b82650f51afc067dac5e4fd7be6a25baab0f-dirty
    digest_only: [/sensors/depth/*, /perception/*, /control/*, /estimation/*, /mpc/policy, /sensors/joint_state, /sensors/imu, /engine/*]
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
      cpu_vector_features: "sse4.2 avx avx2 fma"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2"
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
    hash: "36d034d17ad77afe1c94165adb84d2bd"
    messages: 44376
    reason: "issue 10: foothold polygons seeded near the robot (depth capped at 2 cm of room beyond the inset, then the nearest 0.5 m band around the robot, the deepest in it): a tread's polygons were all off to one side"
    commit: 6518b82650f51afc067dac5e4fd7be6a25baab0f-dirty
    digest_only: [/sensors/depth/*, /perception/*, /control/*, /estimation/*, /mpc/policy, /sensors/joint_state, /sensors/imu, /engine/*]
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
      cpu_vector_features: "sse4.2 avx avx2 fma"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2"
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
    hash: "64fd7ac7d6f821ea8a0ff1216ea1e49a"
    messages: 51778
    reason: "issue 10: foothold polygons seeded near the robot (depth capped at 2 cm of room beyond the inset, then the nearest 0.5 m band around the robot, the deepest in it): a tread's polygons were all off to one side"
    commit: 6518b82650f51afc067dac5e4fd7be6a25baab0f-dirty
    digest_only: [/sensors/depth/*, /perception/*, /control/*, /estimation/*, /mpc/policy, /sensors/joint_state, /sensors/imu, /engine/*]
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
      cpu_vector_features: "sse4.2 avx avx2 fma"
      opencv_dispatch: "sse4.1 sse4.2 avx fma3 avx2"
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

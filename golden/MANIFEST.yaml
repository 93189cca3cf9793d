# Golden logs: written by `terrace golden update` (only those whose log hash changed). The same build fingerprint, or an identical hash, is compared bit for bit; across fingerprints `terrace verify` replays the golden through the other build within replay_tolerances; tolerances are for `verify --mode tolerance` on closed-loop logs. duration: the golden covers the scenario's first duration seconds. digest_only: channels the golden keeps as per-window digests, not bytes (a thinned golden: compared bit for bit, not replayable).
format: 1
goldens:
  - scenario: scenarios/stand.yaml
    log: stand.mcap
    seed: 1
    hash: "b29e83b255e168a8419bdefc07a63431"
    messages: 24601
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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
  - scenario: scenarios/stand_slope15.yaml
    log: stand_slope15.mcap
    seed: 2
    hash: "a78c62ca847cd2c0a6521d7c9b4ca34c"
    messages: 21001
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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
  - scenario: scenarios/drop_settle.yaml
    log: drop_settle.mcap
    seed: 3
    hash: "bf036de403d137f7dbc2954ec361ab92"
    messages: 8401
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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
  - scenario: scenarios/trot_in_place.yaml
    log: trot_in_place.mcap
    seed: 11
    duration: 5
    hash: "1d3e2bd1f9e6da4e7b8a69cb69ba11e7"
    messages: 20062
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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
  - scenario: scenarios/trot_flat.yaml
    log: trot_flat.mcap
    seed: 12
    duration: 5
    hash: "b6cde02131226930397231b74db74b7a"
    messages: 20063
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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
  - scenario: scenarios/turn_in_place.yaml
    log: turn_in_place.mcap
    seed: 13
    duration: 5
    hash: "9c5b9e964476f7cbb8dd4ca28335a250"
    messages: 20063
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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
  - scenario: scenarios/velocity_steps.yaml
    log: velocity_steps.mcap
    seed: 14
    hash: "e0941f980f37b5c2d8de199ee6a4d1eb"
    messages: 20064
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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
  - scenario: scenarios/push_recovery.yaml
    log: push_recovery.mcap
    seed: 15
    duration: 5
    hash: "8c6532e0b8d004e35d40cb4ab876dbb0"
    messages: 20064
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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
  - scenario: scenarios/perceive_step.yaml
    log: perceive_step.mcap
    seed: 21
    duration: 1
    hash: "d709dd84d0752d4e6866e7a43f034804"
    messages: 4087
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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
    hash: "8c0f103f30238cf4710de6f65d71a8ae"
    messages: 4087
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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
    hash: "76ddeb0ce92f690311b477f7961eccb3"
    messages: 4087
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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
    hash: "fe843a11b613a08b56e412a3406761a2"
    messages: 65899
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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
    hash: "e66786b895031e14ec01dbf282833c73"
    messages: 49415
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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
    hash: "897a3e76a273fa2e12ab302b85b21248"
    messages: 57657
    reason: "issue 11: the supervisor's /supervisor/state in every mpc golden; default latencies from the seed's budget table (cameras 6.5 ms, perception 19, MPC 7.5, WBC 1.5)"
    commit: e2a259d4cc656d12a3df4c105b06f1c0dda4668d-dirty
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

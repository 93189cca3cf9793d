# Golden logs: written by `terrace golden update` (only those whose log hash changed). The same build fingerprint, or an identical hash, is compared bit for bit; across fingerprints `terrace verify` replays the golden through the other build within replay_tolerances; tolerances are for `verify --mode tolerance` on closed-loop logs. duration: the golden covers the scenario's first duration seconds. digest_only: channels the golden keeps as per-window digests, not bytes (a thinned golden: compared bit for bit, not replayable).
format: 1
goldens:
  - scenario: scenarios/stand.yaml
    log: stand.mcap
    seed: 1
    hash: "75efa1ce8527ce42483d62296758ab0f"
    messages: 24601
    reason: "issue 11: the estimator gates a stance leg's odometry velocity on its innovation (a moving foot whose switch still reads contact no longer drags the base velocity; a stuck switch is distrusted) and every log has the safety layer's /control/safety channel (the feed-forward cut where the drive would saturate)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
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
    hash: "54ec90af5470b87eee6abe3d0601ac6f"
    messages: 21001
    reason: "issue 11: the estimator gates a stance leg's odometry velocity on its innovation (a moving foot whose switch still reads contact no longer drags the base velocity; a stuck switch is distrusted) and every log has the safety layer's /control/safety channel (the feed-forward cut where the drive would saturate)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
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
    hash: "9aca906f4ca8c40d2e4df499053ebd05"
    messages: 8415
    reason: "issue 11: the estimator gates a stance leg's odometry velocity on its innovation (a moving foot whose switch still reads contact no longer drags the base velocity; a stuck switch is distrusted) and every log has the safety layer's /control/safety channel (the feed-forward cut where the drive would saturate)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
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
    hash: "43aaf197d13d969ba061ad94aae97600"
    messages: 20062
    reason: "issue 11: the estimator gates a stance leg's odometry velocity on its innovation (a moving foot whose switch still reads contact no longer drags the base velocity; a stuck switch is distrusted) and every log has the safety layer's /control/safety channel (the feed-forward cut where the drive would saturate)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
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
    hash: "55e49276058aba4cdbab90e1da8cd8c3"
    messages: 20064
    reason: "issue 11: the estimator gates a stance leg's odometry velocity on its innovation (a moving foot whose switch still reads contact no longer drags the base velocity; a stuck switch is distrusted) and every log has the safety layer's /control/safety channel (the feed-forward cut where the drive would saturate)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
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
    hash: "bbe84b852e4767524f028323dfdaf149"
    messages: 20063
    reason: "issue 11: the estimator gates a stance leg's odometry velocity on its innovation (a moving foot whose switch still reads contact no longer drags the base velocity; a stuck switch is distrusted) and every log has the safety layer's /control/safety channel (the feed-forward cut where the drive would saturate)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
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
    hash: "3f5d8a0218ad43abb89ecb5866d97924"
    messages: 20065
    reason: "issue 11: the estimator gates a stance leg's odometry velocity on its innovation (a moving foot whose switch still reads contact no longer drags the base velocity; a stuck switch is distrusted) and every log has the safety layer's /control/safety channel (the feed-forward cut where the drive would saturate)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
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
    hash: "23e0eb91cece33087ebdcdebaaebdffe"
    messages: 20064
    reason: "issue 11: the estimator gates a stance leg's odometry velocity on its innovation (a moving foot whose switch still reads contact no longer drags the base velocity; a stuck switch is distrusted) and every log has the safety layer's /control/safety channel (the feed-forward cut where the drive would saturate)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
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
    hash: "4b5452d52f816a0b40eeb9923863c28d"
    messages: 4087
    reason: "issue 11: the estimator gates a stance leg's odometry velocity on its innovation (a moving foot whose switch still reads contact no longer drags the base velocity; a stuck switch is distrusted) and every log has the safety layer's /control/safety channel (the feed-forward cut where the drive would saturate)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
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
    hash: "6911b84c80285a1ab2e801ceaff1eedf"
    messages: 4087
    reason: "issue 11: the estimator gates a stance leg's odometry velocity on its innovation (a moving foot whose switch still reads contact no longer drags the base velocity; a stuck switch is distrusted) and every log has the safety layer's /control/safety channel (the feed-forward cut where the drive would saturate)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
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
    hash: "517e5b139442745aff966acadc22ce41"
    messages: 4087
    reason: "issue 11: the estimator gates a stance leg's odometry velocity on its innovation (a moving foot whose switch still reads contact no longer drags the base velocity; a stuck switch is distrusted) and every log has the safety layer's /control/safety channel (the feed-forward cut where the drive would saturate)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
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
    hash: "025eb734a7fc7b9d43f647b6e65691dc"
    messages: 65907
    reason: "issue 10: climbing an edge the swing's x-y path waits until the height profile is over it (stairs_18's front feet caught on risers close ahead), and stepping down the trunk pitches by 1.3 x the slope, not 1.0 (the hind shanks crossed the edge they had left)"
    commit: 7ce1777db646c513e6c54e971ea3a88f1b0f623e-dirty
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
    hash: "de0f8a8297a750726bb633f5311d9021"
    messages: 49415
    reason: "issue 10: climbing an edge the swing's x-y path waits until the height profile is over it (stairs_18's front feet caught on risers close ahead), and stepping down the trunk pitches by 1.3 x the slope, not 1.0 (the hind shanks crossed the edge they had left)"
    commit: 7ce1777db646c513e6c54e971ea3a88f1b0f623e-dirty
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
    hash: "0589698040a2720e79d156cb9ac54953"
    messages: 57658
    reason: "issue 10: climbing an edge the swing's x-y path waits until the height profile is over it (stairs_18's front feet caught on risers close ahead), and stepping down the trunk pitches by 1.3 x the slope, not 1.0 (the hind shanks crossed the edge they had left)"
    commit: 7ce1777db646c513e6c54e971ea3a88f1b0f623e-dirty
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
    hash: "d8cccddce0c9d8c3750407ba84bd8996"
    messages: 14343
    reason: "issue 10: climbing an edge the swing's x-y path waits until the height profile is over it (stairs_18's front feet caught on risers close ahead), and stepping down the trunk pitches by 1.3 x the slope, not 1.0 (the hind shanks crossed the edge they had left)"
    commit: 7ce1777db646c513e6c54e971ea3a88f1b0f623e-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
    hash: "08392c1da10d2cf97b27197db9babb0a"
    messages: 14036
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/contact_missing.yaml
    log: fault_contact_missing.mcap
    seed: 314
    duration: 3.5
    hash: "d60e0cc84d5c35418dbab3e84948b690"
    messages: 14036
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/cpu_load.yaml
    log: fault_cpu_load.mcap
    seed: 319
    duration: 3.5
    hash: "9733b240defb20eabe2d6bbaec91c3ee"
    messages: 12955
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/dead_joint.yaml
    log: fault_dead_joint.mcap
    seed: 323
    duration: 3.5
    hash: "11ec7e4820ee2ba0f9aaf4e881fb453a"
    messages: 14292
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/depth_noise.yaml
    log: fault_depth_noise.mcap
    seed: 302
    duration: 3.5
    hash: "fc54b4d3d5089e7de59fb484402452af"
    messages: 14389
    reason: "issue 10: climbing an edge the swing's x-y path waits until the height profile is over it (stairs_18's front feet caught on risers close ahead), and stepping down the trunk pitches by 1.3 x the slope, not 1.0 (the hind shanks crossed the edge they had left)"
    commit: 7ce1777db646c513e6c54e971ea3a88f1b0f623e-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
    hash: "57fc48fc702f2b15ef4cd2cba95ef400"
    messages: 14036
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/encoder_stuck.yaml
    log: fault_encoder_stuck.mcap
    seed: 312
    duration: 3.5
    hash: "c78e489e812408e4417f83e06bd3eee9"
    messages: 14036
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/estimator_drift.yaml
    log: fault_estimator_drift.mcap
    seed: 315
    duration: 3.5
    hash: "ea2054490b1a3d02f35045c037cb5db5"
    messages: 14036
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/friction_change.yaml
    log: fault_friction_change.mcap
    seed: 324
    duration: 3.5
    hash: "5361c26e1924bef45f0d7d2312be8a44"
    messages: 14036
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/imu_bias.yaml
    log: fault_imu_bias.mcap
    seed: 308
    duration: 3.5
    hash: "8cded8c8cc8237e6b795f2505dcc0329"
    messages: 14037
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/imu_drift.yaml
    log: fault_imu_drift.mcap
    seed: 309
    duration: 3.5
    hash: "85f1fccffe45b043dd025458695462e5"
    messages: 14036
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/imu_noise.yaml
    log: fault_imu_noise.mcap
    seed: 310
    duration: 3.5
    hash: "2680091c616a414f761ab5c988f473db"
    messages: 14036
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/motion_blur.yaml
    log: fault_motion_blur.mcap
    seed: 304
    duration: 3.5
    hash: "2244a79c8e0d014e8c480ebc777b7c55"
    messages: 14389
    reason: "issue 10: climbing an edge the swing's x-y path waits until the height profile is over it (stairs_18's front feet caught on risers close ahead), and stepping down the trunk pitches by 1.3 x the slope, not 1.0 (the hind shanks crossed the edge they had left)"
    commit: 7ce1777db646c513e6c54e971ea3a88f1b0f623e-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
    hash: "ab92aed3108d4cb6110bd3d67198949f"
    messages: 14039
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/mpc_overrun.yaml
    log: fault_mpc_overrun.mcap
    seed: 316
    duration: 3.5
    hash: "3e11c04913c058f4535ca62ce6a48a06"
    messages: 14038
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/mpc_skip.yaml
    log: fault_mpc_skip.mcap
    seed: 317
    duration: 3.5
    hash: "a1aa69a66edcdc88e73dc46028ee27ba"
    messages: 13947
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/payload.yaml
    log: fault_payload.mcap
    seed: 325
    duration: 3.5
    hash: "f37c76ca3d1f9231a6b1bdf28c187be1"
    messages: 14037
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/perception_overrun.yaml
    log: fault_perception_overrun.mcap
    seed: 307
    duration: 3.5
    hash: "6f1e2e970e6b4104a095e796efda276a"
    messages: 14390
    reason: "issue 10: climbing an edge the swing's x-y path waits until the height profile is over it (stairs_18's front feet caught on risers close ahead), and stepping down the trunk pitches by 1.3 x the slope, not 1.0 (the hind shanks crossed the edge they had left)"
    commit: 7ce1777db646c513e6c54e971ea3a88f1b0f623e-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
    hash: "63f22fcdfae3d04d5240986e62c990bc"
    messages: 14036
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/release_jitter.yaml
    log: fault_release_jitter.mcap
    seed: 320
    duration: 3.5
    hash: "4c2b5274a5cf4f24301a8aa1865bdb55"
    messages: 14036
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/sensor_delay.yaml
    log: fault_sensor_delay.mcap
    seed: 306
    duration: 3.5
    hash: "89c5e43c12487de6a19651e892fd12f6"
    messages: 14389
    reason: "issue 10: climbing an edge the swing's x-y path waits until the height profile is over it (stairs_18's front feet caught on risers close ahead), and stepping down the trunk pitches by 1.3 x the slope, not 1.0 (the hind shanks crossed the edge they had left)"
    commit: 7ce1777db646c513e6c54e971ea3a88f1b0f623e-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
    hash: "7d5b196f23458cfb2131258eb9f5d717"
    messages: 14391
    reason: "issue 10: climbing an edge the swing's x-y path waits until the height profile is over it (stairs_18's front feet caught on risers close ahead), and stepping down the trunk pitches by 1.3 x the slope, not 1.0 (the hind shanks crossed the edge they had left)"
    commit: 7ce1777db646c513e6c54e971ea3a88f1b0f623e-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
    hash: "20335ff08bdc48550e632e2e33b2bb38"
    messages: 14389
    reason: "issue 10: climbing an edge the swing's x-y path waits until the height profile is over it (stairs_18's front feet caught on risers close ahead), and stepping down the trunk pitches by 1.3 x the slope, not 1.0 (the hind shanks crossed the edge they had left)"
    commit: 7ce1777db646c513e6c54e971ea3a88f1b0f623e-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
    hash: "5741b6bcdd82a73dff4931cb3ec607c5"
    messages: 14036
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/weak_joint.yaml
    log: fault_weak_joint.mcap
    seed: 322
    duration: 3.5
    hash: "671ecd572602d4458ac524fcac19b094"
    messages: 14090
    reason: "issue 11: one short golden per fault type (the supervisor state, fault events and safety layer in full; the rest as digests)"
    commit: c8efe1ec47324152e1fce4e369c669d891f4eb6c-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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
  - scenario: scenarios/faults/map_frame_jump.yaml
    log: fault_map_frame_jump.mcap
    seed: 326
    duration: 3.5
    hash: "a40c98fb9a560d9ad84a76978ad7a907"
    messages: 14424
    reason: "issue 10: climbing an edge the swing's x-y path waits until the height profile is over it (stairs_18's front feet caught on risers close ahead), and stepping down the trunk pitches by 1.3 x the slope, not 1.0 (the hind shanks crossed the edge they had left)"
    commit: 7ce1777db646c513e6c54e971ea3a88f1b0f623e-dirty
    digest_only: [/sensors/*, /perception/*, /control/joint_command, /control/wbc_status, /estimation/*, /mpc/*, /engine/*, /sim/*]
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

# Golden logs: written by `terrace golden update` (only those whose log hash changed). The same build fingerprint, or an identical hash, is compared bit for bit; across fingerprints `terrace verify` replays the golden through the other build within replay_tolerances; tolerances are for `verify --mode tolerance` on closed-loop logs. duration: the golden covers the scenario's first duration seconds. digest_only: channels the golden keeps as the checkpoints' per-window digests, not bytes (compared bit for bit, not replayable: `terrace golden materialize NAME` re-records the full log from the scenario, seed and commit). commit: the build that made the golden (dirty_diff: the hash of its uncommitted diff).
format: 1
goldens:
  - scenario: scenarios/stand.yaml
    log: stand.mcap
    seed: 1
    hash: "176c86fc36ecc68f5506c85a3c291e2a"
    messages: 24601
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "aa642f901dec046e6a9fa4f49d46b4cd"
    messages: 21001
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "6637aa7e58d51b1230b192b918b6a079"
    messages: 8415
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "46f54aae3ca949ef08c4a18d051a08a3"
    messages: 20061
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "1c95a4078a369dfbf64e6d686058761a"
    messages: 20061
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "80663ea31f4895738b82b8efb8a44727"
    messages: 20061
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "87197a713b64da37568cf145166a49c3"
    messages: 20064
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "4eeb7c561940866aef935bd56aba7340"
    messages: 20061
    reason: "pushed: the supervisor observes the external force and limits the speed to 0.3 m/s while it acts"
    commit: 11cb808dae3a4449c1c37bd7a0cfd15aa9788f0b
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
    hash: "9c803043daba78467b238d53ab53b6b4"
    messages: 4083
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "e7ea4ddf633599f17a91af3dee222d39"
    messages: 4083
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "3cafffa31346a642cb62da5080108d2b"
    messages: 4084
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "ffa7d55ef9ab519c653ce016aaf2aa82"
    messages: 65910
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "043b13313f880b8295ff68763dc5fee3"
    messages: 49415
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "c9fb6abb17e58d9349189ac609775970"
    messages: 57656
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "d51f06a1cad88dd52953feb721c0f52a"
    messages: 14341
    reason: "the supervisor state reports terrain_relief_m while map_stale acts (flat here: BLIND as before, the states unchanged)"
    commit: 108b11ee6d47f1873edfe896b59aef6150996ebe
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
    hash: "3b60953a80de38473262c835c3a2fd42"
    messages: 14034
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "6eadf52ce35fbebdd416aad50c86733b"
    messages: 14035
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "5482c28762866314398cde967e99a60b"
    messages: 12956
    reason: "the supervisor's compute_slow detector: CPU load, release jitter and overruns now slow the robot to 0.3 m/s from the outputs' timing"
    commit: 292a840f33ba3a535b9c20945f7fa345bfbcc462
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
  - scenario: scenarios/faults/dead_joint.yaml
    log: fault_dead_joint.mcap
    seed: 323
    duration: 3.5
    hash: "5702151bb69648f4df76864f77269d70"
    messages: 14273
    reason: "the estimator tells a sliding foot (its load cell reads a force) from a stuck switch: in these faults a loaded foot that moved had its switch distrusted (contact_implausible); now it is sliding (slipping, mpc_skip), or nothing (a slide shorter than 0.1 s), and a slide lowers the friction the MPC and the WBC plan with"
    commit: ae2e36f22fd6448ef728692175d1b3ce7c71a796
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
    hash: "d860c467a573c3d13f082eaa369d05ea"
    messages: 14388
    reason: "depth_degraded: the supervisor now reports the depth fault from the images (0.15 s after the onset) and limits the speed to 0.3 m/s"
    commit: 9149577cffffb7ebe8fb58ea9e9873838155d17f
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
    hash: "6ad8152f19549a9085c8f3d2f91a2092"
    messages: 14034
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "7093f733ec715c387437c3a311e4fb73"
    messages: 14033
    reason: "the estimator tells a sliding foot (its load cell reads a force) from a stuck switch: in these faults a loaded foot that moved had its switch distrusted (contact_implausible); now it is sliding (slipping, mpc_skip), or nothing (a slide shorter than 0.1 s), and a slide lowers the friction the MPC and the WBC plan with"
    commit: ae2e36f22fd6448ef728692175d1b3ce7c71a796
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
    hash: "71dd48bc9c9d189556e4b331754c96fa"
    messages: 14035
    reason: "the estimator's consistency monitor: the drifting heading makes its innovations inconsistent (sensors_inconsistent), and the supervisor slows to 0.3 m/s"
    commit: cb8e8277580b4f3f354f11ef311e066cf414c1a4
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
  - scenario: scenarios/faults/friction_change.yaml
    log: fault_friction_change.mcap
    seed: 324
    duration: 3.5
    hash: "c7e7051a60d003cb7f779a40726a4870"
    messages: 14035
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "a36427f651aa0989569b7c775c669002"
    messages: 14036
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "43934fb90345c94ac7d7262f03dd33a1"
    messages: 14034
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "aa57b11af67fe84cfac47523cc5912b3"
    messages: 14036
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "dfa3f30863c1a423cbc04c180a02384c"
    messages: 14388
    reason: "depth_degraded: the supervisor now reports the depth fault from the images (0.15 s after the onset) and limits the speed to 0.3 m/s"
    commit: 9149577cffffb7ebe8fb58ea9e9873838155d17f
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
    hash: "72d00d24439bd417b96c30254b76aea6"
    messages: 14049
    reason: "the estimator tells a sliding foot (its load cell reads a force) from a stuck switch: in these faults a loaded foot that moved had its switch distrusted (contact_implausible); now it is sliding (slipping, mpc_skip), or nothing (a slide shorter than 0.1 s), and a slide lowers the friction the MPC and the WBC plan with"
    commit: ae2e36f22fd6448ef728692175d1b3ce7c71a796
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
  - scenario: scenarios/faults/mpc_overrun.yaml
    log: fault_mpc_overrun.mcap
    seed: 316
    duration: 3.5
    hash: "2d8578a89d9198f34c03737230d87447"
    messages: 13797
    reason: "SAFE_STOP's speed limit at 0 now stops the MPC in a four-foot stance (SupervisorCommand.stop) before the standing controller takes over, instead of trotting in place"
    commit: 108b11ee6d47f1873edfe896b59aef6150996ebe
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
  - scenario: scenarios/faults/mpc_skip.yaml
    log: fault_mpc_skip.mcap
    seed: 317
    duration: 3.5
    hash: "192235da473107a3999a9b17b3dd185b"
    messages: 13951
    reason: "the estimator tells a sliding foot (its load cell reads a force) from a stuck switch: in these faults a loaded foot that moved had its switch distrusted (contact_implausible); now it is sliding (slipping, mpc_skip), or nothing (a slide shorter than 0.1 s), and a slide lowers the friction the MPC and the WBC plan with"
    commit: ae2e36f22fd6448ef728692175d1b3ce7c71a796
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
  - scenario: scenarios/faults/payload.yaml
    log: fault_payload.mcap
    seed: 325
    duration: 3.5
    hash: "b5fe26621c5d29c4a259e98ecdd8580d"
    messages: 14038
    reason: "the supervisor's payload detector: the carried 10 kg is weighed from the feet's normal forces and slows the robot to 0.3 m/s"
    commit: 2b5a2c29ae267ce36b2bba9f436e8a1df75ef9ab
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
  - scenario: scenarios/faults/perception_overrun.yaml
    log: fault_perception_overrun.mcap
    seed: 307
    duration: 3.5
    hash: "a6a5f6b4df30c4892d5d06fc99f89508"
    messages: 14335
    reason: "the supervisor's compute_slow detector: CPU load, release jitter and overruns now slow the robot to 0.3 m/s from the outputs' timing"
    commit: 292a840f33ba3a535b9c20945f7fa345bfbcc462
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
    hash: "fdcfdfffbe523465a584458b6a983890"
    messages: 14035
    reason: "pushed: the supervisor observes the external force and limits the speed to 0.3 m/s while it acts"
    commit: 11cb808dae3a4449c1c37bd7a0cfd15aa9788f0b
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
  - scenario: scenarios/faults/release_jitter.yaml
    log: fault_release_jitter.mcap
    seed: 320
    duration: 3.5
    hash: "379e3ad706ea27d733b6dd07aa4a4c88"
    messages: 12700
    reason: "the supervisor's compute_slow detector: CPU load, release jitter and overruns now slow the robot to 0.3 m/s from the outputs' timing"
    commit: 292a840f33ba3a535b9c20945f7fa345bfbcc462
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
    hash: "cd399d62fa44c30db99a9b6ec518219f"
    messages: 14385
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "6e5a90889ea63d704a442645868571b1"
    messages: 14389
    reason: "the supervisor state reports terrain_relief_m while map_stale acts (flat here: BLIND as before, the states unchanged)"
    commit: 108b11ee6d47f1873edfe896b59aef6150996ebe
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
    hash: "6e8eeffffe2575bbefa5cf22c0c71d81"
    messages: 14386
    reason: "depth_degraded: the supervisor now reports the depth fault from the images (0.15 s after the onset) and limits the speed to 0.3 m/s"
    commit: 9149577cffffb7ebe8fb58ea9e9873838155d17f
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
    hash: "cf6a9b28cc1362c8eafd0ae690c37101"
    messages: 14034
    reason: "timing model: latencies drawn per release from the seed's measured ranges, distinct camera/perception/MPC phases, overruns skip releases (every golden's task events and what follows from them change)"
    commit: 23c4c40b3da86f5bcca26d70a530cd9240943489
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
    hash: "3f573b4fd679fe197c581e5838fdaada"
    messages: 14122
    reason: "the estimator tells a sliding foot (its load cell reads a force) from a stuck switch: in these faults a loaded foot that moved had its switch distrusted (contact_implausible); now it is sliding (slipping, mpc_skip), or nothing (a slide shorter than 0.1 s), and a slide lowers the friction the MPC and the WBC plan with"
    commit: ae2e36f22fd6448ef728692175d1b3ce7c71a796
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
    hash: "fa1b2ac3e60e4708ecba64584900ccf7"
    messages: 14422
    reason: "map_relocalized: the supervisor reports the map frame's jump and limits the speed to 0.3 m/s for 1.5 s"
    commit: 29bad025e16120d23d66093f659ad89bb39507ec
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

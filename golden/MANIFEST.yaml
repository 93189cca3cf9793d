# Golden logs: written by `terrace golden update`. Tolerances apply only when a run's build fingerprint differs from the golden's; the same fingerprint is compared bit for bit.
format: 1
goldens:
  - scenario: scenarios/stand.yaml
    log: stand.mcap
    seed: 1
    hash: "33fb20b4ebff73282756f00c825e67d0"
    messages: 24601
    reason: "initial golden logs: standing controller on flat ground, 15° ramp and a 10 cm drop"
    commit: bbe6691e75ea4489f1f64a739b8f51fac5ebc28b-dirty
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
      mesa: "22.3.6-1+deb12u2"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
    tolerances:
      default: 9.9999999999999995e-07
      /control/joint_command: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
  - scenario: scenarios/stand_slope15.yaml
    log: stand_slope15.mcap
    seed: 2
    hash: "7ca33c5afb8752a9730615e718266b93"
    messages: 21001
    reason: "initial golden logs: standing controller on flat ground, 15° ramp and a 10 cm drop"
    commit: bbe6691e75ea4489f1f64a739b8f51fac5ebc28b-dirty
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
      mesa: "22.3.6-1+deb12u2"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
    tolerances:
      default: 9.9999999999999995e-07
      /control/joint_command: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
  - scenario: scenarios/drop_settle.yaml
    log: drop_settle.mcap
    seed: 3
    hash: "04ef2537f9f06e689a01715a50209374"
    messages: 8401
    reason: "initial golden logs: standing controller on flat ground, 15° ramp and a 10 cm drop"
    commit: bbe6691e75ea4489f1f64a739b8f51fac5ebc28b-dirty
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
      mesa: "22.3.6-1+deb12u2"
      protobuf: "3.21.12"
      yaml-cpp: "0.7.0"
      zstd: "1.5.4"
      xxhash: "801"
      cpu_vector_features: "sse4.2 avx avx2 fma avx512f"
    tolerances:
      default: 9.9999999999999995e-07
      /control/joint_command: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001

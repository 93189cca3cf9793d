# Golden logs: written by `terrace golden update`. Tolerances apply only when a run's build fingerprint differs from the golden's; the same fingerprint is compared bit for bit.
format: 1
goldens:
  - scenario: scenarios/stand.yaml
    log: stand.mcap
    seed: 1
    hash: "33fb20b4ebff73282756f00c825e67d0"
    messages: 24601
    reason: "blind locomotion stack (estimator, NMPC, WBC) and its five trot scenarios; standing goldens unchanged in content (schemas carry the new message types)"
    commit: c80e508e90dcbaf27b979a8b6a6f9a306001229a-dirty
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
      default: 1e-06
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
    reason: "blind locomotion stack (estimator, NMPC, WBC) and its five trot scenarios; standing goldens unchanged in content (schemas carry the new message types)"
    commit: c80e508e90dcbaf27b979a8b6a6f9a306001229a-dirty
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
      default: 1e-06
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
    reason: "blind locomotion stack (estimator, NMPC, WBC) and its five trot scenarios; standing goldens unchanged in content (schemas carry the new message types)"
    commit: c80e508e90dcbaf27b979a8b6a6f9a306001229a-dirty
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
      default: 1e-06
      /control/joint_command: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
  - scenario: scenarios/trot_in_place.yaml
    log: trot_in_place.mcap
    seed: 11
    hash: "95d602c510420e193d240700fe7b03e5"
    messages: 35963
    reason: "MPC derivatives in closed form (leg Jacobian and ∂(Jq̇)/∂q, rigid-body block) instead of ceres::Jet; model mass properties from RigidBodyDynamics: same equations, different rounding; SQP iteration 4.6 → 2.3 ms"
    commit: 6f161203f28f881dbcda0df00bf6e8ef9eae0213-dirty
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
      default: 1e-06
      /control/joint_command: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
  - scenario: scenarios/trot_flat.yaml
    log: trot_flat.mcap
    seed: 12
    hash: "7e2996a8408d19c482fff25ee6798587"
    messages: 71964
    reason: "MPC derivatives in closed form (leg Jacobian and ∂(Jq̇)/∂q, rigid-body block) instead of ceres::Jet; model mass properties from RigidBodyDynamics: same equations, different rounding; SQP iteration 4.6 → 2.3 ms"
    commit: 6f161203f28f881dbcda0df00bf6e8ef9eae0213-dirty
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
      default: 1e-06
      /control/joint_command: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
  - scenario: scenarios/turn_in_place.yaml
    log: turn_in_place.mcap
    seed: 13
    hash: "6def85d6744be786e0efb1f1322e94d6"
    messages: 35964
    reason: "MPC derivatives in closed form (leg Jacobian and ∂(Jq̇)/∂q, rigid-body block) instead of ceres::Jet; model mass properties from RigidBodyDynamics: same equations, different rounding; SQP iteration 4.6 → 2.3 ms"
    commit: 6f161203f28f881dbcda0df00bf6e8ef9eae0213-dirty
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
      default: 1e-06
      /control/joint_command: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
  - scenario: scenarios/velocity_steps.yaml
    log: velocity_steps.mcap
    seed: 14
    hash: "5a42a753563495b37f717d481c3a0027"
    messages: 53965
    reason: "MPC derivatives in closed form (leg Jacobian and ∂(Jq̇)/∂q, rigid-body block) instead of ceres::Jet; model mass properties from RigidBodyDynamics: same equations, different rounding; SQP iteration 4.6 → 2.3 ms"
    commit: 6f161203f28f881dbcda0df00bf6e8ef9eae0213-dirty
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
      default: 1e-06
      /control/joint_command: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
  - scenario: scenarios/push_recovery.yaml
    log: push_recovery.mcap
    seed: 15
    hash: "b454d2214a71e55ca31ac53f5a0b28c6"
    messages: 35965
    reason: "MPC derivatives in closed form (leg Jacobian and ∂(Jq̇)/∂q, rigid-body block) instead of ceres::Jet; model mass properties from RigidBodyDynamics: same equations, different rounding; SQP iteration 4.6 → 2.3 ms"
    commit: 6f161203f28f881dbcda0df00bf6e8ef9eae0213-dirty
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
      default: 1e-06
      /control/joint_command: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
  - scenario: scenarios/perceive_step.yaml
    log: perceive_step.mcap
    seed: 21
    hash: "3fcea97cfe6663289d1c9beafea064be"
    messages: 7373
    reason: "perception publishes /perception/planes (foxglove.SceneUpdate: plane boundaries, convex regions, normals) for Foxglove's 3D panel"
    commit: ce20601d8ff6a05edea862a494739a70603f6c99-dirty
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
      default: 1e-06
      /control/joint_command: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
  - scenario: scenarios/perceive_slope.yaml
    log: perceive_slope.mcap
    seed: 22
    hash: "3eeed41d60e660ddc1c7108b64cf0dfe"
    messages: 7373
    reason: "perception publishes /perception/planes (foxglove.SceneUpdate: plane boundaries, convex regions, normals) for Foxglove's 3D panel"
    commit: ce20601d8ff6a05edea862a494739a70603f6c99-dirty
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
      default: 1e-06
      /control/joint_command: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001
  - scenario: scenarios/perceive_gap.yaml
    log: perceive_gap.mcap
    seed: 23
    hash: "bf8bdc7eeb04813389af1e4245ccac1a"
    messages: 7373
    reason: "perception publishes /perception/planes (foxglove.SceneUpdate: plane boundaries, convex regions, normals) for Foxglove's 3D panel"
    commit: ce20601d8ff6a05edea862a494739a70603f6c99-dirty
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
      default: 1e-06
      /control/joint_command: 0.01
      /sensors/foot_contact: 0.01
      /sensors/imu: 0.0001
      /sensors/joint_state: 0.0001
      /sim/ground_truth: 0.0001

# Requirements checked on a log: terrace check LOG --requirements scenarios/requirements.yaml
# (docs/FAULTS.md). Fault reactions (EARS: WHEN fault, the supervisor SHALL be in
# one of `states`, for the condition that answers the fault (the fault table's
# detected_by), within `within` s of the fault's start, ...), the seed's
# latency budget (§67.9: point cloud 10 ms, elevation map 15 + analysis 10 ms,
# MPC 10 ms, WBC 2.5 ms), no false alarm and recovery. Speeds are the trunk's
# measured horizontal speed (averaged over 0.5 s, a gait cycle's stride
# oscillation less), held from `within` to the window's end.
requirements:
  - id: REQ-CAM-LOSS
    text: WHEN all cameras are lost for more than 0.5 s, the supervisor SHALL enter MAP_FROZEN within 0.6 s and limit the speed to 0.3 m/s within 1.5 s, and the robot SHALL NOT fall.
    when: {fault: camera_dropout, target: all, min_duration: 0.5}
    states: [MAP_FROZEN, BLIND, SAFE_STOP]
    within: 0.6
    speed: {max: 0.3, within: 1.5}
    no_fall: true
  - id: REQ-CAM-PARTIAL
    text: WHEN one camera is lost or repeats an old frame for more than 0.5 s while another still sees, the supervisor SHALL report camera_degraded within 0.6 s and limit the speed to 0.3 m/s within 1.5 s, and the robot SHALL NOT fall.
    when: {fault: [camera_dropout, stale_image], target: [front, rear], min_duration: 0.5}
    conditions: [camera_degraded]
    within: 0.6
    speed: {max: 0.3, within: 1.5}
    no_fall: true
  - id: REQ-MAP-STALE
    # Blind only where the known map under and ahead of the robot is flat (relief ≤ blind_relief_m,
    # 3 cm): elsewhere the robot stops on the frozen map (MAP_FROZEN, speed → 0; tests/supervisor/test_degraded_on_steps.cpp).
    text: WHEN no image reaches the map for more than 1 s, the supervisor SHALL report map_stale within 1.1 s, running the MPC blind where the known terrain under and ahead of the robot is flat and stopping on the frozen map elsewhere, and the robot SHALL NOT fall.
    when: {fault: camera_dropout, target: all, min_duration: 1.0}
    conditions: [map_stale]
    within: 1.1
    no_fall: true
  - id: REQ-STALE-IMAGE
    text: WHEN every camera repeats an old frame for more than 1 s, the supervisor SHALL enter MAP_FROZEN within 0.6 s.
    when: {fault: stale_image, target: all, min_duration: 1.0}
    states: [MAP_FROZEN, BLIND, SAFE_STOP]
    within: 0.6
    no_fall: true
  - id: REQ-SDF-STALE
    # Only an overrun past 102.5 ms leaves the newest update older than perception_timeout_s (0.15 s)
    # where the supervisor looks: the age peaks at the period (50 ms) + the latency, less the
    # supervisor's tick (2.5 ms). A shorter one is judged by REQ-TIMING-NO-FALL alone.
    text: WHEN the perception update overruns past 102.5 ms, the supervisor SHALL flag SDF_STALE within 0.2 s and the MPC keeps the previous SDF.
    when: {fault: perception_overrun, min_duration: 0.3, parameters: {latency_ms: {above: 102.5}}}
    states: [SDF_STALE, MAP_FROZEN, BLIND, MPC_FALLBACK, SAFE_STOP]
    within: 0.2
    no_fall: true
  - id: REQ-MPC-LATE
    # Only an overrun past 17.5 ms makes a policy late where the supervisor looks: its age peaks at
    # the MPC period (10 ms) + the latency, less the supervisor's tick (2.5 ms), against
    # policy_timeout_s (25 ms). A shorter one is judged by REQ-TIMING-NO-FALL alone.
    text: WHEN the MPC's policies come late (an overrun past 17.5 ms), the supervisor SHALL enter MPC_FALLBACK within 50 ms and the speed SHALL be at most 0.2 m/s from 1 s on.
    when: {fault: mpc_overrun, parameters: {latency_ms: {above: 17.5}}}
    states: [MPC_FALLBACK, SAFE_STOP]
    within: 0.05
    speed: {max: 0.2, within: 1.0}
    no_fall: true
  - id: REQ-MPC-SKIP
    text: WHEN MPC cycles are skipped, the supervisor SHALL enter MPC_FALLBACK within 50 ms.
    when: {fault: mpc_skip}
    states: [MPC_FALLBACK, SAFE_STOP]
    within: 0.05
    no_fall: true
  - id: REQ-MPC-NONCONV
    text: WHEN the MPC does not converge, the supervisor SHALL enter MPC_FALLBACK (the previous policy held) within 40 ms.
    when: {fault: mpc_nonconvergence}
    states: [MPC_FALLBACK, SAFE_STOP]
    within: 0.04
    no_fall: true
  - id: REQ-ENCODER-STUCK
    text: WHEN a joint encoder freezes (its readings repeat while its drive is driven) for more than 0.1 s, the supervisor SHALL report encoder_frozen within 0.1 s and limit the speed to 0.3 m/s within 1.5 s, and the robot SHALL NOT fall.
    when: {fault: encoder_stuck, min_duration: 0.1}
    conditions: [encoder_frozen]
    within: 0.1
    speed: {max: 0.3, within: 1.5}
    no_fall: true
  - id: REQ-DRIVE-DEAD
    # 20 joint states off the drive's law (50 ms), then the next 50 ms report.
    text: WHEN a drive gives no torque for more than 0.1 s, the supervisor SHALL report actuator_fault within 0.1 s, and the robot SHALL NOT fall.
    when: {fault: dead_joint, min_duration: 0.1}
    conditions: [actuator_fault]
    within: 0.1
    no_fall: true
  - id: REQ-DRIVE-WEAK
    # A drive at gain g is off by (1 - g) of what it is asked: past the detector's 30 % share only
    # below 0.7 (0.6 with margin), and only while asked for more than 3 N m / (1 - g): its leg's next
    # stance, within half a gait cycle (0.4 s), then 50 ms of samples and the next report.
    text: WHEN a drive's torque is scaled by 0.6 or less for more than 0.5 s, the supervisor SHALL report actuator_fault within 0.5 s, and the robot SHALL NOT fall.
    when: {fault: weak_joint, min_duration: 0.5, parameters: {gain: {max: 0.6}}}
    conditions: [actuator_fault]
    within: 0.5
    no_fall: true
  - id: REQ-CONTACT-STUCK-ON
    text: WHEN a foot's contact switch is stuck reading contact, the estimator SHALL distrust it (supervisor condition contact_implausible) within 0.6 s, the speed SHALL be limited to 0.3 m/s within 1.5 s, and the robot SHALL NOT fall.
    when: {fault: contact_false}
    conditions: [contact_implausible]
    within: 0.6
    speed: {max: 0.3, within: 1.5}
    no_fall: true
  - id: REQ-CONTACT-STUCK-OFF
    text: WHEN a foot's contact switch is stuck reading no contact for more than 1.1 s, the estimator SHALL distrust it within 1.1 s, and the robot SHALL NOT fall.
    when: {fault: contact_missing, min_duration: 1.1}
    conditions: [contact_implausible]
    within: 1.1
    no_fall: true
  - id: REQ-SENSOR-NO-FALL
    text: WHEN any single sensor fault without a detection clause of its own is injected (depth noise, sunlight holes, motion blur, sensor delay, IMU bias / noise / drift, encoder noise, a stuck encoder, a camera lost), the robot SHALL NOT fall.
    when: {fault: [depth_noise, sunlight_holes, motion_blur, sensor_delay, imu_bias, imu_noise, imu_drift, encoder_noise, encoder_stuck, camera_dropout]}
    no_fall: true
  - id: REQ-COMPUTE-LOAD
    # The bound: half the map timeout (1 s), so the slow-down starts before a map
    # coming late would turn the robot blind; the detector judges a task's last 10
    # outputs, 0.5 s at perception's 20 Hz. Below 1.6x a stretched release stays
    # within the 1.5 periods the detector allows and the drawn latencies mostly
    # within the schedule's range: judged by REQ-TIMING-NO-FALL alone.
    text: WHEN the CPU is loaded (a task's period and compute stretched 1.6x or more), the supervisor SHALL report compute_slow within 0.5 s and limit the speed to 0.3 m/s within 1.5 s, and the robot SHALL NOT fall.
    when: {fault: cpu_load, min_duration: 0.5, parameters: {factor: {min: 1.6}}}
    conditions: [compute_slow]
    within: 0.5
    speed: {max: 0.3, within: 1.5}
    no_fall: true
  - id: REQ-COMPUTE-JITTER
    # Outputs later than the schedule's largest latency plus one supervisor tick: a
    # jitter of 10 ms or more makes 3 of a task's 10 outputs that late within 0.5 s
    # (perception's 15-23 ms leaves the least room). The bound as REQ-COMPUTE-LOAD's.
    text: WHEN a task's releases jitter by 10 ms or more, the supervisor SHALL report compute_slow within 0.5 s and the robot SHALL NOT fall.
    when: {fault: release_jitter, min_duration: 0.5, parameters: {max_ms: {min: 10}}}
    conditions: [compute_slow]
    within: 0.5
    no_fall: true
  - id: REQ-PAYLOAD
    # The supervisor averages the feet's normal forces over a trot cycle (0.8 s) and
    # flags more than 5 kg above the robot's 38.8 kg; the nominal courses read within
    # ±3.3 kg (slopes and stairs move it), so 9 kg is always seen. 1 s: the hazard, drives
    # driven to their limit by the extra weight, builds over strides, not steps.
    text: WHEN a payload of 9 kg or more is carried for more than 1 s, the supervisor SHALL report payload within 1 s and limit the speed to 0.3 m/s within 1.5 s, and the robot SHALL NOT fall.
    when: {fault: payload, min_duration: 1.0, parameters: {mass: {min: 9}}}
    conditions: [payload]
    within: 1.0
    speed: {max: 0.3, within: 1.5}
    no_fall: true
  # The estimator's normalized innovations, averaged with a 0.25 s time constant, read
  # 0.03-0.15 on the courses and are flagged above 0.3 (sensors_inconsistent). 1 s: the
  # MPC's horizon, so the robot slows before a plan made from an estimate the filter no
  # longer trusts runs out. The sizes: the smallest of each type this detector sees.
  # The depth images' own quality (engine/supervisor/image_quality.hpp): 3 bad images of a
  # camera's last 5 (20 Hz: 0.1-0.2 s). 0.5 s: half the map's staleness timeout, so the
  # perceptive MPC has fused at most 10 such images per camera before the speed comes down.
  - id: REQ-DEPTH-NOISE
    text: WHEN a camera's depth noise reaches 0.01 z² or more (5x the model's) for more than 0.5 s, the supervisor SHALL report depth_degraded within 0.5 s, and the robot SHALL NOT fall.
    when: {fault: depth_noise, min_duration: 0.5, parameters: {stddev_per_m2: {min: 0.01}}}
    conditions: [depth_degraded]
    within: 0.5
    no_fall: true
  - id: REQ-SUNLIGHT-HOLES
    # 20 patches of 8 px take 14-16 % of a 212 x 120 image (the courses' cameras), twice the nominal 6 % that goes dark between frames.
    text: WHEN sunlight blinds a camera in 20 or more patches of 8 px or more for more than 0.5 s, the supervisor SHALL report depth_degraded within 0.5 s, and the robot SHALL NOT fall.
    when: {fault: sunlight_holes, min_duration: 0.5, parameters: {patches: {min: 20}, radius_px: {min: 8}}}
    conditions: [depth_degraded]
    within: 0.5
    no_fall: true
  - id: REQ-MOTION-BLUR
    text: WHEN a camera's depth is smeared over 7 px or more for more than 0.5 s, the supervisor SHALL report depth_degraded within 0.5 s, and the robot SHALL NOT fall.
    when: {fault: motion_blur, min_duration: 0.5, parameters: {length_px: {min: 7}}}
    conditions: [depth_degraded]
    within: 0.5
    no_fall: true
  - id: REQ-MAP-JUMP
    # The localization's map frame moving by 1 cm or 0.25 degrees between two of its 10 Hz
    # messages (engine/supervisor map_relocalized). 0.2 s: two messages, within the first of
    # the MPC's 0.5 s blend time constants toward the moved frame.
    text: WHEN the localization's map frame jumps (1 cm or 0.25 degrees or more), the supervisor SHALL report map_relocalized within 0.2 s, and the robot SHALL NOT fall.
    when: {fault: map_frame_jump, min_duration: 0.2}
    conditions: [map_relocalized]
    within: 0.2
    no_fall: true
  - id: REQ-PUSH
    # The external force the supervisor observes (wrench_observer.hpp), low-passed over 0.1 s
    # above 65 N: 100 N reads 65 N 0.105 s after the onset. 0.25 s: within the 0.4 s half gait
    # cycle in which the stance feet must take the push (the next touch-down moves the footholds).
    text: WHEN the trunk is pushed with 100 N or more for 0.2 s or more, the supervisor SHALL report pushed within 0.25 s, and the robot SHALL NOT fall.
    when: {fault: push, min_duration: 0.2, parameters: {"|force|": {min: 100}}}
    conditions: [pushed]
    within: 0.25
    no_fall: true
  - id: REQ-SLIP
    # The estimator reports a loaded stance foot that slides for 0.1 s (slip_samples). On
    # ground that gives 0.05 or less, the trot's first stance after the onset slides: 0.4 s
    # (a stance phase) + 0.1 s + one report (0.05 s) = 0.55 s. Without a reaction the trot
    # falls 1.4-1.9 s after such a drop (μ 0.03-0.05, fault_friction_change's scenario).
    text: WHEN the ground's friction coefficient drops to 0.05 or less for 0.5 s or more, the supervisor SHALL report slipping within 0.6 s, and the robot SHALL NOT fall.
    when: {fault: friction_change, min_duration: 0.5, parameters: {mu: {max: 0.05}}}
    conditions: [slipping]
    within: 0.6
    no_fall: true
  - id: REQ-ENCODER-NOISE
    text: WHEN the encoders are noisy by 0.01 rad or more for more than 1 s, the supervisor SHALL report sensors_inconsistent within 1 s, and the robot SHALL NOT fall.
    when: {fault: encoder_noise, min_duration: 1.0, parameters: {stddev: {min: 0.01}}}
    conditions: [sensors_inconsistent]
    within: 1.0
    no_fall: true
  - id: REQ-GYRO-NOISE
    text: WHEN the gyro is noisy by 0.1 rad/s or more for more than 1 s, the supervisor SHALL report sensors_inconsistent within 1 s, and the robot SHALL NOT fall.
    when: {fault: imu_noise, target: gyro, min_duration: 1.0, parameters: {stddev: {min: 0.1}}}
    conditions: [sensors_inconsistent]
    within: 1.0
    no_fall: true
  - id: REQ-GYRO-DRIFT
    # A gyro bias of 1 rad/s (roll) fells the trot without a reaction, 0.6 rad/s does not
    # (fault_imu_bias's scenario, 3 s): detected before the drift reaches half of what it
    # survives, 0.3 rad/s, which at 0.1 rad/s² is 3 s. The estimator's consistency test
    # sees a bias of about 0.25 rad/s (the NIS averaged over 0.25 s).
    text: WHEN the gyro drifts at 0.1 rad/s² or more for 3 s or more, the supervisor SHALL report sensors_inconsistent within 3 s, and the robot SHALL NOT fall.
    when: {fault: imu_drift, target: gyro, min_duration: 3.0, parameters: {"|rate|": {min: 0.1}}}
    conditions: [sensors_inconsistent]
    within: 3.0
    no_fall: true
  - id: REQ-IMU-DELAY
    text: WHEN the IMU's readings are delayed by 50 ms or more for more than 1 s, the supervisor SHALL report sensors_inconsistent within 1 s, and the robot SHALL NOT fall.
    when: {fault: sensor_delay, target: imu, min_duration: 1.0, parameters: {delay_ms: {min: 50}}}
    conditions: [sensors_inconsistent]
    within: 1.0
    no_fall: true
  - id: REQ-TIMING-NO-FALL
    text: WHEN any single timing fault is injected (CPU load, release jitter, MPC or perception overrun, skipped MPC cycles, non-convergence), the robot SHALL NOT fall.
    when: {fault: [cpu_load, release_jitter, mpc_overrun, mpc_skip, mpc_nonconvergence, perception_overrun]}
    no_fall: true
  - id: REQ-ESTIMATION-NO-FALL
    text: WHEN the localization's map frame jumps (up to 5 cm / 2°, a loop closure) or the heading drifts, the robot SHALL NOT fall (the MPC's view of the map blends to the new frame).
    when: {fault: [map_frame_jump, estimator_drift]}
    no_fall: true
  - id: REQ-NO-FALSE-ALARM
    text: Before any fault (in a nominal run, the whole run), the supervisor SHALL report NOMINAL with no condition active.
    no_false_alarm: true
  - id: REQ-RECOVERY
    # The bound is derived from the design, not measured: a camera period (0.1 s) + a perception
    # period and latency (0.075 s) + three milder steps of recover_after_s (0.6 s) + a report (0.05 s) = 0.83 s.
    text: WHEN a camera, perception or MPC fault ends, the supervisor SHALL be back to NOMINAL within 1 s, unless it stopped (SAFE_STOP latches).
    when: {fault: [camera_dropout, stale_image, perception_overrun, mpc_overrun, mpc_skip, mpc_nonconvergence]}
    recovery: {within: 1.0}
  - id: REQ-LAT-END-TO-END
    text: A depth image SHALL reach the joint commands within 50 ms of its capture (seed §67.9), outside timing and camera faults.
    end_to_end: {max_ms: 50}
  - id: REQ-LAT-PERCEPTION
    text: The perception update (elevation map + analysis) SHALL stay within its 25 ms budget.
    latency: {task: perception, max_ms: 25}
  - id: REQ-LAT-MPC
    text: The MPC solve SHALL stay within its 10 ms budget.
    latency: {task: mpc, max_ms: 10}
  - id: REQ-LAT-WBC
    text: The WBC solve SHALL stay within its 2.5 ms budget.
    latency: {task: controller, max_ms: 2.5}

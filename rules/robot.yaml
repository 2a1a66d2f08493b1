# IDRO's body as the needs model introspects it (the paper's robot: a wheeled base, two
# grippers and no multi-fingered hand, a ring of 12 ultrasonic sensors, a camera).
# engine/reuse/models.py turns this into CLIPS facts: capability (name value), limit (name number),
# grasp-type (shape action).
name: IDRO
base: wheeled
hands:
  grippers: 2
  multi_fingered: false
sensors:
  ultrasonic: 12
  camera: {far_field_m: 6.0, near_field_m: 0.8}
limits:
  payload_kg: 1.5
  # what the arm slides along the floor by pushing it low (the sim measured a 0.4 m box pushed
  # 0.3 m: 0.28 m at 3 kg, 0.23 m at 8 kg, 0.12 m at 15 kg, 0.02 m at 25 kg)
  push_kg: 8
  reach_m: 0.8
  lift_min_m: 0.3
  lift_max_m: 1.2
# The typed grasp the grippers perform for each object shape (Fig. 7: a can -> GraspCylinder).
# A shape not listed here cannot be grasped.
grasp_types:
  cylinder: GraspCylinder
  box: GraspBox
# What the robot can do; a sub-task needing anything else is refused (rules/needs.clp).
effectors: [navigate, grasp, push, pull, vacuum, open-door, handover, throw, pour]

# The bring-case skeleton (the paper's Fig. 2) the bench varies into a 1k-case base.
# `{obj}` is the case's handling object. Context values are drawn from the lists below.
subtasks:
  - {name: Find_object, target: "{location}", obj: "{obj}",
     actions: [[FindLocationFromKB, "{obj}"], [FindLocationFromVision, far-field]]}
  - {name: Move_to_location, target: "{obj}",
     actions: [[InvokePathPlanner, "{obj}"], [Navigation, "{obj}"], [FindLocationFromVision, near-field, "2.1", 2]]}
  - {name: Grasp_object, obj: "{obj}",
     actions: [[CalculateGraspType, ""], [InvokeArmMotionPlanner, "{obj}"], [MoveArm, "{obj}"],
               [PreshapeGripper, "", "3.2", 1], [Grasp, "{obj}"], [StowArm, ""]]}
  - {name: Find_object, target: user, actions: [[FindLocationFromKB, user]]}
  - {name: Move_to_location, target: user,
     actions: [[InvokePathPlanner, user], [Navigation, user, "5.1", 1]]}
  - {name: Handover_object, target: user, obj: "{obj}",
     actions: [[IdentifyUser, user], [HandOver, ""], [StowArm, ""]]}
vary:
  Location: [bedroom, kitchen, living_room, bathroom, dining_room, study, hall]
  Identity: [father, son, daughter, grandmother, guest]
  Target: [kitchen, living_room, bedroom, dining_room, study]
  Noise: [calm, normal, noisy]
  objects:  # object -> the states it comes in
    coke: [glass, can, bottle]
    cup: [cup]
    book: [box]
    water: [bottle, glass]
    juice: [glass, bottle]
    milk: [bottle, glass]
    remote: [box]
    newspaper: [box]
    apple: [box]

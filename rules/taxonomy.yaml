# IDRO's atomic-action taxonomy (the paper's Table 2, completed to 45 actions) and the
# ten sub-task types of Table 1. A domain expert edits this file; engine/rtdl/taxonomy.py loads it.
#
# category:     movement | grasping | user-interaction | vision | sound | force-tactile | cleaning
# verification: what checks completion: vision | sound | force-tactile | internal (state/planner)
# kind:         effector (moves the body) | perception (senses) | hybrid (effector checked by
#               perception: PreshapeGripper, GraspCylinder, ...) | dialogue (talks with the user)
# params:       name -> type (string | float | integer | boolean | enum(a|b|c)); `value` is the
#               RTDL VALUE attribute, adapted to the context by the cognitive models.
# executed_by:  robot (sim/ runs it behind the Robot interface) | manager (the Robot Task
#               Manager runs it through the Interaction seam)
# takes_target: true when its VALUE is the sub-task's target (an inserted sub-task's actions
#               get the target; a rebound target rebinds them)
# planner:      true for a planning step; a retry the user grants starts again at the last one
# unsupported:  a reason, when the robot (sim/) cannot run this action; a robot action
#               without a sim handler must say why here (tests/test_action_registry.py)
actions:
  # ---- movement -----------------------------------------------------------------------
  InvokePathPlanner:  {category: movement, verification: internal, kind: perception, executed_by: robot, takes_target: true, planner: true,
                       params: {value: "string"}, description: "Plan the shortest collision-free path (A* on the occupancy grid) to the sub-task's target."}
  Navigation:         {category: movement, verification: vision, kind: effector, executed_by: robot, takes_target: true,
                       params: {value: "string"}, description: "Follow the planned path; fails when the base cannot follow its set-points (blocked)."}
  GoToward:           {category: movement, verification: vision, kind: effector, executed_by: robot,
                       params: {value: "string"}, description: "Drive straight toward the target until within reach."}
  GoBetween:          {category: movement, verification: vision, kind: effector, executed_by: robot,
                       params: {value: "string"}, description: "Pass between two obstacles (e.g. a doorway)."}
  GoRight:            {category: movement, verification: internal, kind: effector, executed_by: robot,
                       params: {value: "float"}, description: "Turn right by VALUE degrees (default 90)."}
  GoLeft:             {category: movement, verification: internal, kind: effector, executed_by: robot,
                       params: {value: "float"}, description: "Turn left by VALUE degrees (default 90)."}
  GoForward:          {category: movement, verification: internal, kind: effector, executed_by: robot,
                       params: {value: "float"}, description: "Drive forward VALUE metres."}
  GoBackward:         {category: movement, verification: internal, kind: effector, executed_by: robot,
                       params: {value: "float"}, description: "Drive backward VALUE metres."}
  Stop:               {category: movement, verification: internal, kind: effector, executed_by: robot,
                       params: {}, description: "Stop the base."}
  Wait:               {category: movement, verification: internal, kind: effector, executed_by: robot,
                       params: {value: "float"}, description: "Wait VALUE seconds (simulated)."}
  GoAlong:            {category: movement, verification: vision, kind: effector, executed_by: robot,
                       params: {value: "string"}, description: "Follow along a wall or a piece of furniture."}
  TurnToward:         {category: movement, verification: vision, kind: effector, executed_by: robot,
                       params: {value: "string"}, description: "Rotate the base to face the target."}
  # ---- grasping and manipulation --------------------------------------------------------
  CalculateGraspType: {category: grasping, verification: vision, kind: perception, executed_by: robot,
                       params: {value: "enum(cylinder|box|sphere)"}, description: "Choose the grasp type from the object's shape."}
  InvokeArmMotionPlanner: {category: grasping, verification: internal, kind: perception, executed_by: robot, takes_target: true, planner: true,
                       params: {value: "string"}, description: "Plan the arm's motion (analytic IK) so the gripper reaches the object."}
  MoveArm:            {category: grasping, verification: vision, kind: effector, executed_by: robot,
                       params: {value: "string"}, description: "Move the arm along the planned motion (to the object, or 'stow')."}
  PreshapeGripper:    {category: grasping, verification: vision, kind: hybrid, executed_by: robot,
                       params: {value: "enum(cylinder|box|sphere)"}, description: "Open and shape the gripper for the grasp, checked by vision."}
  Grasp:              {category: grasping, verification: force-tactile, kind: hybrid, executed_by: robot,
                       params: {value: "string"}, description: "Generic grasp with a multi-fingered hand; IDRO's grippers substitute a typed grasp."}
  GraspCylinder:      {category: grasping, verification: vision, kind: hybrid, executed_by: robot,
                       params: {value: "string"}, description: "Close both gripper pads on a cylinder (can, glass, bottle), checked by vision."}
  GraspBox:           {category: grasping, verification: vision, kind: hybrid, executed_by: robot,
                       params: {value: "string"}, description: "Close both gripper pads on a box-shaped object (a book)."}
  HandOver:           {category: grasping, verification: force-tactile, kind: hybrid, executed_by: robot,
                       params: {value: "enum(normally|politely|carefully)"}, description: "Offer the held object at the user's hand and release it there."}
  Release:            {category: grasping, verification: force-tactile, kind: effector, executed_by: robot,
                       params: {value: "string"}, description: "Open the gripper and put the held object down at the target."}
  ThrowObject:        {category: grasping, verification: vision, kind: hybrid, executed_by: robot,
                       params: {value: "string"}, description: "Release the held object while moving the arm, so it lands in the target (wastebasket)."}
  StowArm:            {category: grasping, verification: internal, kind: effector, executed_by: robot,
                       params: {}, description: "Fold the arm for driving."}
  PushWithArm:        {category: grasping, verification: force-tactile, kind: effector, executed_by: robot,
                       params: {value: "float"}, description: "Push the object VALUE metres away from the robot; when the sub-task's target is a person, toward them (the robot stands on the object's far side, target far-side:PERSON), stopping short of them."}
  PullWithArm:        {category: grasping, verification: force-tactile, kind: effector, executed_by: robot,
                       params: {value: "float"}, description: "Pull the object VALUE metres toward the robot."}
  SwingDoor:          {category: grasping, verification: force-tactile, kind: hybrid, executed_by: robot, takes_target: true,
                       params: {value: "enum(open|close)"}, description: "Turn the door about its hinge until it is open (or closed)."}
  Pour:               {category: grasping, verification: vision, kind: hybrid, executed_by: robot,
                       params: {value: "string"}, description: "Tilt the held container over the target (a plant, a glass) and back, checked by vision."}
  # ---- cleaning -------------------------------------------------------------------------
  Vacuum:             {category: cleaning, verification: vision, kind: effector, executed_by: robot,
                       params: {value: "string"}, description: "Sweep the room's free floor area with the vacuum nozzle."}
  # ---- user interaction -----------------------------------------------------------------
  GetVoiceCommandFromUser: {category: user-interaction, verification: sound, kind: dialogue, executed_by: manager,
                       params: {value: "string"}, description: "Listen for the user's spoken command."}
  GetTextCommandFromUser: {category: user-interaction, verification: internal, kind: dialogue, executed_by: manager,
                       params: {value: "string"}, description: "Read the user's typed command or answer."}
  PromptToUserVoice:  {category: user-interaction, verification: sound, kind: dialogue, executed_by: manager,
                       params: {value: "string"}, description: "Say VALUE to the user."}
  PromptToUserText:   {category: user-interaction, verification: internal, kind: dialogue, executed_by: manager,
                       params: {value: "string"}, description: "Show VALUE to the user."}
  AskUserConfirmation: {category: user-interaction, verification: internal, kind: dialogue, executed_by: manager,
                       params: {value: "string"}, description: "Ask the user a yes/no question and wait for the answer."}
  # ---- vision capability ----------------------------------------------------------------
  FindLocationFromVision: {category: vision, verification: vision, kind: perception, executed_by: robot,
                       params: {value: "enum(far-field|near-field)"}, description: "Locate the object with the robot's camera: far-field (room scale) or near-field (identify at arm's reach)."}
  FindLocationFromKB: {category: vision, verification: internal, kind: perception, executed_by: robot, takes_target: true,
                       params: {value: "string"}, description: "Look the target up in the world model (objects, users, places)."}
  CheckQuantityWater: {category: vision, verification: vision, kind: perception, executed_by: robot,
                       params: {value: "float"}, description: "Estimate the liquid level in a container."}
  CheckStability:     {category: vision, verification: vision, kind: perception, executed_by: robot,
                       params: {}, description: "Check that the held or placed object is upright and still."}
  CheckDoorState:     {category: vision, verification: vision, kind: perception, executed_by: robot, takes_target: true,
                       params: {}, description: "See whether the door is open or closed."}
  DetectObstacle:     {category: vision, verification: vision, kind: perception, executed_by: robot,
                       params: {}, description: "Check the path ahead for obstacles (ultrasonic ring and camera)."}
  IdentifyUser:       {category: vision, verification: vision, kind: perception, executed_by: robot,
                       params: {value: "string"}, description: "Recognise the user in front of the robot."}
  CheckCoverage:      {category: vision, verification: vision, kind: perception, executed_by: robot,
                       params: {value: "float"}, description: "Measure the share of the room's floor the vacuum has covered (VALUE is the required fraction)."}
  # ---- sound ----------------------------------------------------------------------------
  LocalizeSoundSource: {category: sound, verification: sound, kind: perception, executed_by: robot,
                       params: {}, description: "Turn toward the direction a voice comes from."}
  MeasureNoiseLevel:  {category: sound, verification: sound, kind: perception, executed_by: robot, unsupported: "the simulation models no ambient sound (only where a speaker's voice comes from); the noise level is the context's",
                       params: {}, description: "Measure the ambient noise (calm, normal, noisy)."}
  # ---- force / tactile ------------------------------------------------------------------
  CheckGripForce:     {category: force-tactile, verification: force-tactile, kind: perception, executed_by: robot,
                       params: {}, description: "Read the finger pads' contact: is the object still held?"}
  DetectContact:      {category: force-tactile, verification: force-tactile, kind: perception, executed_by: robot,
                       params: {}, description: "Detect contact between the gripper (or bumper) and the environment."}

subtasks:
  Find_object:      {description: "Find the location of an object (or a person)", usual: [FindLocationFromKB, FindLocationFromVision]}
  Move_to_location: {description: "Navigate to the location", usual: [InvokePathPlanner, Navigation, FindLocationFromVision]}
  Grasp_object:     {description: "Grasp an object", usual: [CalculateGraspType, InvokeArmMotionPlanner, MoveArm, PreshapeGripper, GraspCylinder]}
  Throw_object:     {description: "Release an object while moving the arm", usual: [InvokeArmMotionPlanner, ThrowObject, StowArm]}
  Open_door:        {description: "Open (or close: SwingDoor's value) a door", usual: [CheckDoorState, InvokeArmMotionPlanner, SwingDoor, StowArm]}
  Handover_object:  {description: "Hand over an object", usual: [IdentifyUser, HandOver, StowArm]}
  Wait:             {description: "Wait for a moment", usual: [Wait]}
  Get_command:      {description: "Get a command from the user", usual: [PromptToUserText, GetTextCommandFromUser]}
  Push_object:      {description: "Push an object", usual: [InvokeArmMotionPlanner, PushWithArm, StowArm]}
  Pull_object:      {description: "Pull an object", usual: [InvokeArmMotionPlanner, PullWithArm, StowArm]}
  # Beyond Table 1: three sub-task types the seed library's vacuum, put-away and watering tasks need.
  Clean_area:       {description: "Vacuum a room's floor", usual: [Vacuum, CheckCoverage]}
  Pour_liquid:      {description: "Pour from the held container onto or into the target", usual: [InvokeArmMotionPlanner, Pour, CheckQuantityWater]}
  Place_object:     {description: "Put the held object down at a place", usual: [InvokeArmMotionPlanner, Release, CheckStability, StowArm]}

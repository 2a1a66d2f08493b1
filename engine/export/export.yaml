# What an exported tree says and needs beyond the plan itself (engine/export/tree.py, btcpp.py).
# retry_question: the confirmation a tree asks when a recovery route is exhausted, as the Robot
#   Task Manager's interaction model does (one more try on a yes); {action} is the failed step.
retry_question: "{action} failed again. Shall I try once more?"
# The node that brings the robot to a safe stop (Robot.safe_stop): stop, put down, stow the arm.
safe_stop: {id: SafeStop, description: "Stop the base, put down what is held and stow the arm (Robot.safe_stop)."}
# The ports every atomic action node has, besides `value` (its taxonomy params): what the Robot
# interface's ActionRequest carries. `state` and `user` are the plan's, on the blackboard.
ports:
  subtask: "the sub-task type the action belongs to (Find_object, Grasp_object, ...)"
  target: "STARGET: a room, user, a person, an object kind, a place or door:ROOM"
  object: "SHOBJECT: the object kind the action handles (coke)"
  state: "the object's state or container the plan expects (can, glass)"
  user: "who a 'user' target means: the user's profile id"
# The goal of a task in the planning study's domain (bring_domain.pddl), by task category:
# {object} is the world's object the plan handles, {object_room} where it is, {destination_room}
# the room of the place or room the plan puts it (the domain knows rooms, not places). A
# category not listed has no goal the domain can state (it has no door, vacuum or guide action).
pddl_goals:
  Carrying: ["(user_has {object})"]
  Throwing: ["(at {object} {destination_room})", "(hand_empty)"]
  PuttingAway: ["(at {object} {destination_room})", "(hand_empty)"]
  Searching: ["(robot_at {object_room})"]

# The coke is not in the house: the robot looks in every room, then offers the most similar
# drink the house has (cases/features.yaml's Object table) and brings it on a yes.
name: fault_missing_object
description: "No coke anywhere: the robot searches every room, offers the water and brings it on a yes"
user: father
context: {location: bedroom, time: "20:00", noise: calm}
world: default
faults:
  - {kind: missing_object, object: coke_can}
turns:
  - say: Bring me a coke
  - answer: yes, water is fine   # "I looked in the kitchen, ... found no coke. ...would that do instead?"
expect: {outcome: success, asks: 1}

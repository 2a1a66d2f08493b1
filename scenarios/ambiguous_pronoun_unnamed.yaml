# "her" with nobody named before: the robot asks who is meant and brings the book to her.
name: ambiguous_pronoun_unnamed
description: "Bring her the book (nobody named before)"
user: father
context: {location: bedroom, time: "10:00", noise: calm}
world: {base: default, people: {grandmother: {room: living_room, position: [3.5, 1.6], yaw: 0}}}
turns:
  - say: Bring her the book
  - answer: grandma
expect: {outcome: success, asks: 1}

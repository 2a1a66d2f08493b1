# "her" is the person named last in the session: grandma, found by the first command.
name: ambiguous_pronoun
description: "Where is grandma? Then: bring her the book"
user: father
context: {location: bedroom, time: "10:00", noise: calm}
world: {base: default, people: {grandmother: {room: living_room, position: [3.5, 1.6], yaw: 0}}}
turns:
  - say: Where is grandma?
  - say: Bring her the book
expect: {outcome: success}

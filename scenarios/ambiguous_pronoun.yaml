# "her" is the person named last in the session: grandma, given the cup by the first command.
# She puts the cup down beside her to take the book (her hand is free for the second thing).
name: ambiguous_pronoun
description: "Bring grandma the cup. Then: now bring her the book"
user: father
context: {location: bedroom, time: "10:00", noise: calm}
world: {base: default, people: {grandmother: {room: living_room, position: [3.5, 1.6], yaw: 0}}}
turns:
  - say: Bring grandma the cup
  - say: Now bring her the book
expect: {outcome: success}

commands:
- id: b001
  speaker: father
  room: living_room
  time: "10:05"
  text: Grab me a coke from the kitchen, would you?
  expect: {effect: handed, object: coke, to: father}
- id: b002
  speaker: mother
  room: living_room
  time: "02:30"
  text: I'd love a sip of water, could you bring the bottle over?
  expect: {effect: handed, object: water, to: mother}
- id: b003
  speaker: son
  room: bedroom
  time: "06:15"
  text: yo robot, bring the coke to my room
  expect: {effect: handed, object: coke, to: son}
- id: b004
  speaker: daughter
  room: bedroom
  time: "23:15"
  text: Robot can you bring me the yellow book pleeease
  expect: {effect: handed, object: book, to: daughter}
- id: b005
  speaker: grandmother
  room: living_room
  time: "06:45"
  text: Would you be so kind as to fetch me my cup, dear?
  expect: {effect: handed, object: cup, to: grandmother}
- id: b006
  speaker: guest
  room: living_room
  time: "11:15"
  text: If it isn't too much trouble, might I have the bottle of water?
  expect: {effect: handed, object: water, to: guest}
- id: b007
  speaker: father
  room: bedroom
  time: "00:35"
  text: Take the novel to my wife, she wanted to finish it.
  expect: {effect: handed, object: book, to: mother}
- id: b008
  speaker: mother
  room: kitchen
  time: "15:25"
  text: Please carry the mug through to my husband.
  expect: {effect: handed, object: cup, to: father}
- id: b009
  speaker: son
  room: kitchen
  time: "03:20"
  text: can u take the water to my sister, she's thirsty
  expect: {effect: handed, object: water, to: daughter}
- id: b010
  speaker: daughter
  room: living_room
  time: "06:05"
  text: Give my brother the coke
  expect: {effect: handed, object: coke, to: son}
- id: b011
  speaker: grandmother
  room: bedroom
  time: "15:00"
  text: Take the watering can to my daughter-in-law, there's a good robot.
  expect: {effect: handed, object: watering_can, to: mother}
- id: b012
  speaker: guest
  room: kitchen
  time: "20:25"
  text: Would you kindly bring the book to the elderly lady in the sitting room?
  expect: {effect: handed, object: book, to: grandmother}
- id: b013
  speaker: father
  room: kitchen
  time: "05:05"
  text: My mum's asking for some water, run the bottle over to her.
  expect: {effect: handed, object: water, to: grandmother}
- id: b014
  speaker: mother
  room: bedroom
  time: "17:20"
  text: Bring Grandma the yellow book, please.
  expect: {effect: handed, object: book, to: grandmother}
- id: b015
  speaker: son
  room: living_room
  time: "09:50"
  text: hand my dad the can of coke
  expect: {effect: handed, object: coke, to: father}
- id: b016
  speaker: daughter
  room: kitchen
  time: "21:00"
  text: Can you give mummy her cup
  expect: {effect: handed, object: cup, to: mother}
- id: b017
  speaker: grandmother
  room: living_room
  time: "09:05"
  text: My grandson fancies a cola, so do carry the can to him, dear.
  expect: {effect: handed, object: coke, to: son}
- id: b018
  speaker: guest
  room: living_room
  time: "02:40"
  text: Could you bring the gentleman of the house his mug?
  expect: {effect: handed, object: cup, to: father}
- id: b019
  speaker: father
  room: living_room
  time: "19:10"
  text: Pop into the kitchen and fetch me the watering can.
  expect: {effect: handed, object: watering_can, to: father}
- id: b020
  speaker: mother
  room: living_room
  time: "16:10"
  text: I'm parched. The water bottle, please.
  expect: {effect: handed, object: water, to: mother}
- id: b021
  speaker: son
  room: bedroom
  time: "07:10"
  text: need caffeine. coke. now pls
  expect: {effect: handed, object: coke, to: son}
- id: b022
  speaker: daughter
  room: living_room
  time: "16:25"
  text: I want the green watering can
  expect: {effect: handed, object: watering_can, to: daughter}
- id: b023
  speaker: grandmother
  room: bedroom
  time: "18:35"
  text: Fetch me that novel from the coffee table, would you?
  expect: {effect: handed, object: book, to: grandmother}
- id: b024
  speaker: guest
  room: bedroom
  time: "02:30"
  text: I'd be most grateful if you could bring me the water bottle.
  expect: {effect: handed, object: water, to: guest}
- id: b025
  speaker: father
  room: bedroom
  time: "06:15"
  text: Could you nip and get the mug for me?
  expect: {effect: handed, object: cup, to: father}
- id: b026
  speaker: mother
  room: kitchen
  time: "03:10"
  text: Go and grab the book off the coffee table for me, love.
  expect: {effect: handed, object: book, to: mother}
- id: b027
  speaker: son
  room: living_room
  time: "07:45"
  text: could you bring my grandma the water bottle
  expect: {effect: handed, object: water, to: grandmother}
- id: b028
  speaker: daughter
  room: bedroom
  time: "15:05"
  text: Take the book to my granny she wants to read it to me
  expect: {effect: handed, object: book, to: grandmother}
- id: b029
  speaker: grandmother
  room: kitchen
  time: "20:05"
  text: Carry the can of coke to our visitor, please.
  expect: {effect: handed, object: coke, to: guest}
- id: b030
  speaker: guest
  room: living_room
  time: "11:10"
  text: Might I trouble you for the can of coke from the counter?
  expect: {effect: handed, object: coke, to: guest}
- id: b031
  speaker: father
  room: living_room
  time: "17:40"
  text: Bring the guest a bottle of water, would ya.
  expect: {effect: handed, object: water, to: guest}
- id: b032
  speaker: mother
  room: living_room
  time: "18:55"
  text: Could you hand the watering can to my son?
  expect: {effect: handed, object: watering_can, to: son}
- id: b033
  speaker: son
  room: kitchen
  time: "00:40"
  text: deliver this mug to mum, she's in the lounge
  expect: {effect: handed, object: cup, to: mother}
- id: b034
  speaker: daughter
  room: kitchen
  time: "13:15"
  text: Bring the cup to my dady
  expect: {effect: handed, object: cup, to: father}
- id: b035
  speaker: grandmother
  room: living_room
  time: "20:55"
  text: I should like the white mug brought to me, please.
  expect: {effect: handed, object: cup, to: grandmother}
- id: b036
  speaker: guest
  room: kitchen
  time: "11:45"
  text: Please take the yellow book to the little girl.
  expect: {effect: handed, object: book, to: daughter}
- id: b037
  speaker: father
  room: kitchen
  time: "01:05"
  text: Carry the novel to my daughter, she's been nagging about it all day.
  expect: {effect: handed, object: book, to: daughter}
- id: b038
  speaker: son
  room: bedroom
  time: "22:45"
  text: lemme get the watering can real quick
  expect: {effect: handed, object: watering_can, to: son}
- id: b039
  speaker: father
  room: bedroom
  time: "12:50"
  text: I could murder a coke right about now.
  expect: {effect: handed, object: coke, to: father}
- id: b040
  speaker: grandmother
  room: living_room
  time: "07:30"
  text: A drop of water would be most welcome, dear.
  expect: {effect: handed, object: water, to: grandmother}
- id: b041
  speaker: father
  room: living_room
  time: "02:35"
  text: Chuck the empty coke can in the bin.
  expect: {effect: thrown, object: coke}
- id: b042
  speaker: mother
  room: kitchen
  time: "00:00"
  text: That old mug is chipped, throw it away please.
  expect: {effect: thrown, object: cup}
- id: b043
  speaker: son
  room: bedroom
  time: "10:35"
  text: bin the water bottle, it's empty
  expect: {effect: thrown, object: water}
- id: b044
  speaker: daughter
  room: living_room
  time: "12:55"
  text: Throw the yucky book in the rubbish
  expect: {effect: thrown, object: book}
- id: b045
  speaker: grandmother
  room: living_room
  time: "19:15"
  text: Kindly dispose of that fizzy drink can, dear.
  expect: {effect: thrown, object: coke}
- id: b046
  speaker: guest
  room: living_room
  time: "08:20"
  text: Would you mind discarding the empty water bottle for me?
  expect: {effect: thrown, object: water}
- id: b047
  speaker: father
  room: kitchen
  time: "21:50"
  text: Toss the mug into the wastebasket, it's got a crack.
  expect: {effect: thrown, object: cup}
- id: b048
  speaker: mother
  room: bedroom
  time: "16:10"
  text: Get rid of that coke can, would you? It's empty.
  expect: {effect: thrown, object: coke}
- id: b049
  speaker: son
  room: living_room
  time: "00:45"
  text: yeet the coke into the trash
  expect: {effect: thrown, object: coke}
- id: b050
  speaker: daughter
  room: kitchen
  time: "11:05"
  text: Put the empty water in the bin
  expect: {effect: thrown, object: water}
- id: b051
  speaker: grandmother
  room: kitchen
  time: "12:40"
  text: That novel's falling to bits; put it in the waste-paper basket.
  expect: {effect: thrown, object: book}
- id: b052
  speaker: guest
  room: kitchen
  time: "21:40"
  text: I've finished with the can of coke, could it go in the bin?
  expect: {effect: thrown, object: coke}
- id: b053
  speaker: father
  room: bedroom
  time: "03:45"
  text: The bottle of water's empty, stick it in the bin.
  expect: {effect: thrown, object: water}
- id: b054
  speaker: mother
  room: living_room
  time: "21:40"
  text: Throw out that cup, the handle's come off.
  expect: {effect: thrown, object: cup}
- id: b055
  speaker: son
  room: kitchen
  time: "14:40"
  text: trash the mug lol it's disgusting
  expect: {effect: thrown, object: cup}
- id: b056
  speaker: daughter
  room: bedroom
  time: "02:35"
  text: robot throw away the coke can
  expect: {effect: thrown, object: coke}
- id: b057
  speaker: grandmother
  room: bedroom
  time: "08:05"
  text: Be a dear and pop that empty water bottle into the bin.
  expect: {effect: thrown, object: water}
- id: b058
  speaker: guest
  room: living_room
  time: "13:20"
  text: Could you please put the empty coke can in the wastebasket?
  expect: {effect: thrown, object: coke}
- id: b059
  speaker: father
  room: living_room
  time: "21:35"
  text: Dump the book in the bin, nobody reads it.
  expect: {effect: thrown, object: book}
- id: b060
  speaker: mother
  room: kitchen
  time: "10:30"
  text: Discard the water bottle, it's been open for days.
  expect: {effect: thrown, object: water}
- id: b061
  speaker: son
  room: bedroom
  time: "23:25"
  text: toss that book in the wastebasket, it's trash anyway
  expect: {effect: thrown, object: book}
- id: b062
  speaker: daughter
  room: living_room
  time: "22:20"
  text: Throw the broken cup away
  expect: {effect: thrown, object: cup}
- id: b063
  speaker: grandmother
  room: living_room
  time: "12:05"
  text: Would you throw the old mug out, it's no use to anyone.
  expect: {effect: thrown, object: cup}
- id: b064
  speaker: guest
  room: bedroom
  time: "07:30"
  text: I'm afraid I've emptied the water bottle; might you throw it away?
  expect: {effect: thrown, object: water}
- id: b065
  speaker: father
  room: kitchen
  time: "03:40"
  text: Chuck out the can of coke, it's gone flat.
  expect: {effect: thrown, object: coke}
- id: b066
  speaker: mother
  room: bedroom
  time: "04:10"
  text: Can that tatty yellow book go in the rubbish, please?
  expect: {effect: thrown, object: book}
- id: b067
  speaker: son
  room: living_room
  time: "14:05"
  text: get that mug into the bin
  expect: {effect: thrown, object: cup}
- id: b068
  speaker: daughter
  room: kitchen
  time: "18:25"
  text: Put the coke in the garbage can
  expect: {effect: thrown, object: coke}
- id: b069
  speaker: grandmother
  room: kitchen
  time: "06:40"
  text: Off to the dustbin with that bottle of water, please.
  expect: {effect: thrown, object: water}
- id: b070
  speaker: guest
  room: kitchen
  time: "00:15"
  text: Perhaps you could dispose of the book; it seems quite ruined by the spill.
  expect: {effect: thrown, object: book}
- id: b071
  speaker: father
  room: living_room
  time: "21:40"
  text: Hoover the lounge, will you?
  expect: {effect: vacuumed, room: living_room}
- id: b072
  speaker: mother
  room: kitchen
  time: "12:00"
  text: There are crumbs everywhere in the kitchen.
  expect: {effect: vacuumed, room: kitchen}
- id: b073
  speaker: son
  room: bedroom
  time: "07:35"
  text: vacuum my room pls
  expect: {effect: vacuumed, room: bedroom}
- id: b074
  speaker: daughter
  room: bedroom
  time: "09:40"
  text: Can you do the vacuuming in the bedroom
  expect: {effect: vacuumed, room: bedroom}
- id: b075
  speaker: grandmother
  room: living_room
  time: "04:55"
  text: The sitting room carpet wants a good going-over with the vacuum.
  expect: {effect: vacuumed, room: living_room}
- id: b076
  speaker: guest
  room: living_room
  time: "19:00"
  text: I'm terribly sorry, I've spilled crisps on the living room floor, could you vacuum there?
  expect: {effect: vacuumed, room: living_room}
- id: b077
  speaker: father
  room: kitchen
  time: "12:50"
  text: Run the vacuum cleaner round the kitchen.
  expect: {effect: vacuumed, room: kitchen}
- id: b078
  speaker: mother
  room: bedroom
  time: "00:55"
  text: Give the bedroom a quick hoover, please.
  expect: {effect: vacuumed, room: bedroom}
- id: b079
  speaker: son
  room: living_room
  time: "20:25"
  text: can u vacuum in here, there's dust everywhere
  expect: {effect: vacuumed, room: living_room}
- id: b080
  speaker: daughter
  room: kitchen
  time: "08:15"
  text: The kitchen floor is all dirty, clean it with the vacuum
  expect: {effect: vacuumed, room: kitchen}
- id: b081
  speaker: grandmother
  room: bedroom
  time: "16:50"
  text: Would you hoover around the bed, dear?
  expect: {effect: vacuumed, room: bedroom}
- id: b082
  speaker: guest
  room: kitchen
  time: "18:10"
  text: Would it be possible to vacuum the kitchen? I've dropped some rice.
  expect: {effect: vacuumed, room: kitchen}
- id: b083
  speaker: father
  room: bedroom
  time: "17:20"
  text: Vacuum the sitting room before dinner.
  expect: {effect: vacuumed, room: living_room}
- id: b084
  speaker: mother
  room: living_room
  time: "13:05"
  text: Could you vacuum the front room? The carpet's a mess.
  expect: {effect: vacuumed, room: living_room}
- id: b085
  speaker: son
  room: kitchen
  time: "11:45"
  text: hoover the kitchen real quick
  expect: {effect: vacuumed, room: kitchen}
- id: b086
  speaker: daughter
  room: living_room
  time: "04:45"
  text: There's glitter all over the living room floor
  expect: {effect: vacuumed, room: living_room}
- id: b087
  speaker: grandmother
  room: kitchen
  time: "17:30"
  text: Do run the hoover over this floor, the kitchen's filthy.
  expect: {effect: vacuumed, room: kitchen}
- id: b088
  speaker: guest
  room: bedroom
  time: "21:50"
  text: Would you be able to vacuum this room before I turn in?
  expect: {effect: vacuumed, room: bedroom}
- id: b089
  speaker: father
  room: living_room
  time: "22:45"
  text: The bedroom floor's full of fluff, give it a vacuum.
  expect: {effect: vacuumed, room: bedroom}
- id: b090
  speaker: mother
  room: kitchen
  time: "04:50"
  text: Please vaccum the living room.
  expect: {effect: vacuumed, room: living_room}
- id: b091
  speaker: son
  room: bedroom
  time: "11:25"
  text: bedroom needs vacuuming badly
  expect: {effect: vacuumed, room: bedroom}
- id: b092
  speaker: daughter
  room: bedroom
  time: "23:50"
  text: Make the floor in here clean with the noisy machine
  expect: {effect: vacuumed, room: bedroom}
- id: b093
  speaker: grandmother
  room: living_room
  time: "12:55"
  text: The parlour needs a good hoovering, I'm afraid.
  expect: {effect: vacuumed, room: living_room}
- id: b094
  speaker: guest
  room: living_room
  time: "21:20"
  text: If you have a moment, the kitchen floor could do with vacuuming.
  expect: {effect: vacuumed, room: kitchen}
- id: b095
  speaker: father
  room: kitchen
  time: "07:55"
  text: Suck up all this dirt in the kitchen, would you?
  expect: {effect: vacuumed, room: kitchen}
- id: b096
  speaker: mother
  room: bedroom
  time: "04:20"
  text: Vacuum the room with the bed in it, please.
  expect: {effect: vacuumed, room: bedroom}
- id: b097
  speaker: son
  room: living_room
  time: "13:25"
  text: could you vacuum the family room
  expect: {effect: vacuumed, room: living_room}
- id: b098
  speaker: daughter
  room: kitchen
  time: "06:35"
  text: I dropped cereal on the kitchen floor, can you suck it up
  expect: {effect: vacuumed, room: kitchen}
- id: b099
  speaker: grandmother
  room: bedroom
  time: "21:20"
  text: Go over the bedroom carpet with the vacuum cleaner, there's a dear.
  expect: {effect: vacuumed, room: bedroom}
- id: b100
  speaker: guest
  room: kitchen
  time: "16:15"
  text: Pardon me, would you vacuum the lounge when convenient?
  expect: {effect: vacuumed, room: living_room}
- id: b101
  speaker: father
  room: living_room
  time: "23:40"
  text: Open the bedroom door.
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b102
  speaker: mother
  room: kitchen
  time: "19:05"
  text: Could you open the kitchen door? It's stuffy in here.
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b103
  speaker: son
  room: bedroom
  time: "07:45"
  text: open my door pls
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b104
  speaker: daughter
  room: bedroom
  time: "13:35"
  text: Robot open the door to the living room
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b105
  speaker: grandmother
  room: living_room
  time: "02:50"
  text: Would you open the door through to the kitchen, dear?
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b106
  speaker: guest
  room: living_room
  time: "20:05"
  text: Excuse me, could you open the door to the bedroom?
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b107
  speaker: father
  room: kitchen
  time: "06:15"
  text: Prop open the kitchen door, I'm carrying stuff.
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b108
  speaker: mother
  room: living_room
  time: "21:30"
  text: Please open the door between the lounge and the kitchen.
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b109
  speaker: son
  room: living_room
  time: "01:00"
  text: can u get the bedroom door open
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b110
  speaker: daughter
  room: kitchen
  time: "13:15"
  text: Open the kitchen door I want to go out
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b111
  speaker: grandmother
  room: bedroom
  time: "09:00"
  text: Open this door for me, my hands are full.
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b112
  speaker: guest
  room: kitchen
  time: "16:15"
  text: Would you kindly open the door leading to the living room?
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b113
  speaker: father
  room: bedroom
  time: "05:10"
  text: Get the door to the kitchen open, would you.
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b114
  speaker: mother
  room: bedroom
  time: "13:30"
  text: Open up the bedroom door, love, it's too hot in here.
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b115
  speaker: son
  room: kitchen
  time: "19:10"
  text: kitchen door open pls
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b116
  speaker: daughter
  room: living_room
  time: "11:20"
  text: Open the door to my bedroom
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b117
  speaker: grandmother
  room: kitchen
  time: "12:10"
  text: The kitchen door is shut; be good enough to open it.
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b118
  speaker: guest
  room: bedroom
  time: "22:15"
  text: Might you open the bedroom door? It's rather close in here.
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b119
  speaker: father
  room: living_room
  time: "03:15"
  text: Swing the kitchen door open for me.
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b120
  speaker: mother
  room: kitchen
  time: "08:20"
  text: Could you open the bedroom door for Grandma?
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b121
  speaker: son
  room: bedroom
  time: "21:30"
  text: open the door between the bedroom and the living room
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b122
  speaker: daughter
  room: bedroom
  time: "15:20"
  text: The door is stuck shut, can you open my bedroom door
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b123
  speaker: grandmother
  room: living_room
  time: "05:15"
  text: Open the bedroom door, I'd like to hear the children.
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b124
  speaker: guest
  room: living_room
  time: "09:20"
  text: Would you mind opening the kitchen door for me?
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b125
  speaker: father
  room: kitchen
  time: "21:45"
  text: Somebody shut the kitchen door again, open it back up.
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b126
  speaker: mother
  room: living_room
  time: "16:35"
  text: The door to our room is closed, can you open it?
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b127
  speaker: son
  room: living_room
  time: "03:50"
  text: let some air in, open the kitchen door
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b128
  speaker: daughter
  room: kitchen
  time: "09:05"
  text: Pleeease open the door to the bedroom
  expect: {effect: door_open, door: bedroom}
  closed_doors: [bedroom]
- id: b129
  speaker: grandmother
  room: bedroom
  time: "12:50"
  text: Throw open the kitchen door, there's a good lad.
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b130
  speaker: guest
  room: kitchen
  time: "02:55"
  text: Could the door between the kitchen and the lounge be opened, please?
  expect: {effect: door_open, door: kitchen}
  closed_doors: [kitchen]
- id: b131
  speaker: father
  room: bedroom
  time: "23:40"
  text: Shut the bedroom door, I'm trying to sleep.
  expect: {effect: door_closed, door: bedroom}
- id: b132
  speaker: mother
  room: living_room
  time: "19:30"
  text: Close the kitchen door, the smell is getting everywhere.
  expect: {effect: door_closed, door: kitchen}
- id: b133
  speaker: son
  room: bedroom
  time: "09:20"
  text: close my door
  expect: {effect: door_closed, door: bedroom}
- id: b134
  speaker: daughter
  room: bedroom
  time: "06:20"
  text: Can you shut the bedroom door, the light is coming in
  expect: {effect: door_closed, door: bedroom}
- id: b135
  speaker: grandmother
  room: living_room
  time: "00:40"
  text: Do close the kitchen door, there's a draught.
  expect: {effect: door_closed, door: kitchen}
- id: b136
  speaker: guest
  room: living_room
  time: "21:15"
  text: Would you mind closing the bedroom door? The children are asleep.
  expect: {effect: door_closed, door: bedroom}
- id: b137
  speaker: father
  room: kitchen
  time: "06:15"
  text: Close the kitchen door behind you.
  expect: {effect: door_closed, door: kitchen}
- id: b138
  speaker: mother
  room: bedroom
  time: "21:25"
  text: Pull the bedroom door to, please.
  expect: {effect: door_closed, door: bedroom}
- id: b139
  speaker: son
  room: kitchen
  time: "17:30"
  text: shut the kitchen door ffs it's loud
  expect: {effect: door_closed, door: kitchen}
- id: b140
  speaker: daughter
  room: living_room
  time: "07:35"
  text: Close the door of the kitchen
  expect: {effect: door_closed, door: kitchen}
- id: b141
  speaker: grandmother
  room: bedroom
  time: "14:20"
  text: Kindly shut this door, I want a nap.
  expect: {effect: door_closed, door: bedroom}
- id: b142
  speaker: guest
  room: kitchen
  time: "00:20"
  text: Could you close the kitchen door, please? I'm feeling a chill.
  expect: {effect: door_closed, door: kitchen}
- id: b143
  speaker: father
  room: living_room
  time: "22:10"
  text: Close the door to the bedroom, the kids are sleeping.
  expect: {effect: door_closed, door: bedroom}
- id: b144
  speaker: mother
  room: kitchen
  time: "13:15"
  text: Shut the door between here and the living room.
  expect: {effect: door_closed, door: kitchen}
- id: b145
  speaker: son
  room: living_room
  time: "20:30"
  text: close the bedroom door so my sister can sleep
  expect: {effect: door_closed, door: bedroom}
- id: b146
  speaker: daughter
  room: kitchen
  time: "21:00"
  text: Shut the kitchen door its cold
  expect: {effect: door_closed, door: kitchen}
- id: b147
  speaker: grandmother
  room: kitchen
  time: "23:10"
  text: Close the door to the front room, dear, I'm baking.
  expect: {effect: door_closed, door: kitchen}
- id: b148
  speaker: guest
  room: bedroom
  time: "06:10"
  text: Might I ask you to close the bedroom door? I'd like to rest.
  expect: {effect: door_closed, door: bedroom}
- id: b149
  speaker: father
  room: bedroom
  time: "12:20"
  text: Bang the kitchen door shut, will ya.
  expect: {effect: door_closed, door: kitchen}
- id: b150
  speaker: mother
  room: living_room
  time: "19:05"
  text: Please shut the bedroom door, my son's on a video call.
  expect: {effect: door_closed, door: bedroom}
- id: b151
  speaker: son
  room: bedroom
  time: "06:40"
  text: can you close the door between my room and the lounge
  expect: {effect: door_closed, door: bedroom}
- id: b152
  speaker: daughter
  room: bedroom
  time: "15:05"
  text: Shut the door to the kitchen it smells like onions
  expect: {effect: door_closed, door: kitchen}
- id: b153
  speaker: grandmother
  room: living_room
  time: "15:10"
  text: Draw the bedroom door closed, would you? My granddaughter is napping.
  expect: {effect: door_closed, door: bedroom}
- id: b154
  speaker: guest
  room: living_room
  time: "19:25"
  text: If it's no bother, please close the door to the kitchen.
  expect: {effect: door_closed, door: kitchen}
- id: b155
  speaker: father
  room: kitchen
  time: "05:50"
  text: Shut the door on your way out of the kitchen.
  expect: {effect: door_closed, door: kitchen}
- id: b156
  speaker: mother
  room: bedroom
  time: "18:20"
  text: Close the bedroom door, there's a good robot.
  expect: {effect: door_closed, door: bedroom}
- id: b157
  speaker: son
  room: kitchen
  time: "14:45"
  text: door to the living room, shut it pls
  expect: {effect: door_closed, door: kitchen}
- id: b158
  speaker: daughter
  room: living_room
  time: "08:00"
  text: Close the bedroom door so nobody sees my present
  expect: {effect: door_closed, door: bedroom}
- id: b159
  speaker: grandmother
  room: bedroom
  time: "23:00"
  text: Would you close the kitchen door, dear? The cooking smells drift in here.
  expect: {effect: door_closed, door: kitchen}
- id: b160
  speaker: guest
  room: kitchen
  time: "15:20"
  text: Would you please shut the door that joins the kitchen and the sitting room?
  expect: {effect: door_closed, door: kitchen}
- id: b161
  speaker: grandmother
  room: living_room
  time: "18:55"
  text: Would you walk me to the kitchen, dear? My eyes aren't what they were.
  expect: {effect: guided, person: grandmother, room: kitchen}
- id: b162
  speaker: guest
  room: living_room
  time: "05:25"
  text: Could you show me the way to the kitchen?
  expect: {effect: guided, person: guest, room: kitchen}
- id: b163
  speaker: daughter
  room: bedroom
  time: "09:10"
  text: Take me to the kitchen I'm hungry
  expect: {effect: guided, person: daughter, room: kitchen}
- id: b164
  speaker: father
  room: kitchen
  time: "20:10"
  text: Lead me back to the bedroom.
  expect: {effect: guided, person: father, room: bedroom}
- id: b165
  speaker: mother
  room: living_room
  time: "23:15"
  text: Show my mother-in-law the way to the bedroom, please.
  expect: {effect: guided, person: grandmother, room: bedroom}
- id: b166
  speaker: son
  room: bedroom
  time: "07:10"
  text: take my sister to the kitchen, she wants a snack
  expect: {effect: guided, person: daughter, room: kitchen}
- id: b167
  speaker: father
  room: bedroom
  time: "17:05"
  text: Guide our guest to the kitchen, would you?
  expect: {effect: guided, person: guest, room: kitchen}
- id: b168
  speaker: grandmother
  room: bedroom
  time: "01:55"
  text: Lead my grandson through to the sitting room, would you?
  expect: {effect: guided, person: son, room: living_room}
- id: b169
  speaker: guest
  room: living_room
  time: "20:45"
  text: Would you be so good as to escort me to the bedroom? I'd like to lie down.
  expect: {effect: guided, person: guest, room: bedroom}
- id: b170
  speaker: mother
  room: kitchen
  time: "18:45"
  text: Walk my husband over to the kitchen, dinner's ready.
  expect: {effect: guided, person: father, room: kitchen}
- id: b171
  speaker: daughter
  room: living_room
  time: "16:15"
  text: Bring me back to my bedroom please
  expect: {effect: guided, person: daughter, room: bedroom}
- id: b172
  speaker: son
  room: living_room
  time: "06:35"
  text: show me to the kitchen lol I'm half asleep
  expect: {effect: guided, person: son, room: kitchen}
- id: b173
  speaker: father
  room: living_room
  time: "14:15"
  text: Take my mum to the bedroom, she's tired.
  expect: {effect: guided, person: grandmother, room: bedroom}
- id: b174
  speaker: grandmother
  room: kitchen
  time: "06:25"
  text: Take me along to the front room, I want to sit down.
  expect: {effect: guided, person: grandmother, room: living_room}
- id: b175
  speaker: guest
  room: kitchen
  time: "18:05"
  text: I seem to have lost my bearings; could you lead me back to the living room?
  expect: {effect: guided, person: guest, room: living_room}
- id: b176
  speaker: mother
  room: bedroom
  time: "01:10"
  text: Escort me to the kitchen, would you?
  expect: {effect: guided, person: mother, room: kitchen}
- id: b177
  speaker: daughter
  room: kitchen
  time: "19:00"
  text: Take my brother to the living room
  expect: {effect: guided, person: son, room: living_room}
- id: b178
  speaker: son
  room: kitchen
  time: "02:15"
  text: walk dad to the living room, he's stumbling around in the dark
  expect: {effect: guided, person: father, room: living_room}
- id: b179
  speaker: grandmother
  room: living_room
  time: "12:15"
  text: Please accompany my son to the kitchen, he's hungry.
  expect: {effect: guided, person: father, room: kitchen}
- id: b180
  speaker: father
  room: kitchen
  time: "09:50"
  text: Show the guest to the bedroom.
  expect: {effect: guided, person: guest, room: bedroom}
- id: b181
  speaker: mother
  room: living_room
  time: "04:20"
  text: Lead the way to the bedroom for me, love.
  expect: {effect: guided, person: mother, room: bedroom}
- id: b182
  speaker: guest
  room: bedroom
  time: "14:55"
  text: Would you kindly guide me to the kitchen?
  expect: {effect: guided, person: guest, room: kitchen}
- id: b183
  speaker: daughter
  room: bedroom
  time: "20:50"
  text: Take granny to the kitchen she wants cookies
  expect: {effect: guided, person: grandmother, room: kitchen}
- id: b184
  speaker: son
  room: bedroom
  time: "00:30"
  text: guide me to the lounge
  expect: {effect: guided, person: son, room: living_room}
- id: b185
  speaker: father
  room: bedroom
  time: "07:10"
  text: Walk me to the sitting room, my knee's playing up.
  expect: {effect: guided, person: father, room: living_room}
- id: b186
  speaker: mother
  room: kitchen
  time: "16:05"
  text: Could you guide my daughter to the kitchen? Her snack's ready.
  expect: {effect: guided, person: daughter, room: kitchen}
- id: b187
  speaker: grandmother
  room: bedroom
  time: "06:45"
  text: Would you lead my daughter-in-law to the bedroom?
  expect: {effect: guided, person: mother, room: bedroom}
- id: b188
  speaker: guest
  room: living_room
  time: "01:10"
  text: Might you take the young girl to the kitchen?
  expect: {effect: guided, person: daughter, room: kitchen}
- id: b189
  speaker: daughter
  room: living_room
  time: "19:20"
  text: I want to go to the kitchen, show me the way
  expect: {effect: guided, person: daughter, room: kitchen}
- id: b190
  speaker: son
  room: living_room
  time: "12:45"
  text: take mum to the bedroom pls
  expect: {effect: guided, person: mother, room: bedroom}
- id: b191
  speaker: father
  room: living_room
  time: "22:45"
  text: I'm heading to bed, walk me there.
  expect: {effect: guided, person: father, room: bedroom}
- id: b192
  speaker: mother
  room: bedroom
  time: "13:50"
  text: Help Grandma find her way to the kitchen, please.
  expect: {effect: guided, person: grandmother, room: kitchen}
- id: b193
  speaker: daughter
  room: bedroom
  time: "03:10"
  text: I had a bad dream, take me to the living room
  expect: {effect: guided, person: daughter, room: living_room}
- id: b194
  speaker: father
  room: living_room
  time: "21:10"
  text: Push the chair out of the way.
  expect: {effect: pushed, object: chair}
- id: b195
  speaker: mother
  room: kitchen
  time: "01:05"
  text: Shove the watering can to the back of the counter.
  expect: {effect: pushed, object: watering_can}
- id: b196
  speaker: son
  room: living_room
  time: "10:50"
  text: push the chair away from the sofa
  expect: {effect: pushed, object: chair}
- id: b197
  speaker: daughter
  room: living_room
  time: "10:50"
  text: Push the book away I don't want to read
  expect: {effect: pushed, object: book}
- id: b198
  speaker: grandmother
  room: living_room
  time: "02:50"
  text: Would you push that wooden chair aside, dear, I keep tripping over it.
  expect: {effect: pushed, object: chair}
- id: b199
  speaker: guest
  room: living_room
  time: "21:35"
  text: Could you push the chair back a little, please?
  expect: {effect: pushed, object: chair}
- id: b200
  speaker: father
  room: kitchen
  time: "13:35"
  text: Push the mug away from the edge.
  expect: {effect: pushed, object: cup}
- id: b201
  speaker: mother
  room: living_room
  time: "15:40"
  text: Slide the novel away from me, I'm trying to concentrate.
  expect: {effect: pushed, object: book}
- id: b202
  speaker: son
  room: kitchen
  time: "04:25"
  text: shove the coke away from me
  expect: {effect: pushed, object: coke}
- id: b203
  speaker: daughter
  room: kitchen
  time: "21:50"
  text: Push the water bottle away
  expect: {effect: pushed, object: water}
- id: b204
  speaker: grandmother
  room: kitchen
  time: "11:55"
  text: Nudge the watering can away from my elbow, will you?
  expect: {effect: pushed, object: watering_can}
- id: b205
  speaker: guest
  room: kitchen
  time: "13:50"
  text: Would you push the cup a bit further from me?
  expect: {effect: pushed, object: cup}
- id: b206
  speaker: father
  room: bedroom
  time: "20:10"
  text: Push the chair away from the doorway.
  expect: {effect: pushed, object: chair}
- id: b207
  speaker: mother
  room: kitchen
  time: "08:40"
  text: Push the bottle of water back from the edge, please.
  expect: {effect: pushed, object: water}
- id: b208
  speaker: son
  room: living_room
  time: "00:25"
  text: shove that book across the table away from me
  expect: {effect: pushed, object: book}
- id: b209
  speaker: daughter
  room: living_room
  time: "14:50"
  text: Can you push the chair over there
  expect: {effect: pushed, object: chair}
- id: b210
  speaker: grandmother
  room: living_room
  time: "05:40"
  text: Move that novel away from me, push it along the table.
  expect: {effect: pushed, object: book}
- id: b211
  speaker: guest
  room: kitchen
  time: "10:45"
  text: The can of coke is rather in my way; might you push it aside?
  expect: {effect: pushed, object: coke}
- id: b212
  speaker: father
  room: kitchen
  time: "21:55"
  text: Push that can of coke away, I'm on a diet.
  expect: {effect: pushed, object: coke}
- id: b213
  speaker: mother
  room: living_room
  time: "14:25"
  text: Give the chair a push toward the wall.
  expect: {effect: pushed, object: chair}
- id: b214
  speaker: son
  room: kitchen
  time: "18:20"
  text: push the watering can away, it's dripping on me
  expect: {effect: pushed, object: watering_can}
- id: b215
  speaker: daughter
  room: kitchen
  time: "10:50"
  text: Push the cup away from me it's hot
  expect: {effect: pushed, object: cup}
- id: b216
  speaker: grandmother
  room: kitchen
  time: "01:45"
  text: Do push the mug further away, I'll only knock it over.
  expect: {effect: pushed, object: cup}
- id: b217
  speaker: guest
  room: living_room
  time: "02:15"
  text: Might I ask you to push the book aside so I can set my tea down?
  expect: {effect: pushed, object: book}
- id: b218
  speaker: father
  room: living_room
  time: "14:05"
  text: Shove the book to the far end of the coffee table.
  expect: {effect: pushed, object: book}
- id: b219
  speaker: mother
  room: kitchen
  time: "19:15"
  text: Push away the coke, please, the children will only spill it.
  expect: {effect: pushed, object: coke}
- id: b220
  speaker: son
  room: bedroom
  time: "07:55"
  text: give the chair a shove away from the door
  expect: {effect: pushed, object: chair}
- id: b221
  speaker: daughter
  room: kitchen
  time: "14:30"
  text: Push the green watering can away from me
  expect: {effect: pushed, object: watering_can}
- id: b222
  speaker: grandmother
  room: kitchen
  time: "20:45"
  text: Push that bottle of water away from the edge of the counter, it'll fall.
  expect: {effect: pushed, object: water}
- id: b223
  speaker: father
  room: living_room
  time: "07:10"
  text: Pull the chair over here.
  expect: {effect: pulled, object: chair}
- id: b224
  speaker: mother
  room: living_room
  time: "00:10"
  text: Could you pull the chair closer to the sofa for me?
  expect: {effect: pulled, object: chair}
- id: b225
  speaker: son
  room: kitchen
  time: "19:10"
  text: pull the coke closer
  expect: {effect: pulled, object: coke}
- id: b226
  speaker: daughter
  room: living_room
  time: "09:45"
  text: Pull the chair to me I want to climb
  expect: {effect: pulled, object: chair}
- id: b227
  speaker: grandmother
  room: living_room
  time: "04:35"
  text: Draw that chair nearer to me, would you, dear?
  expect: {effect: pulled, object: chair}
- id: b228
  speaker: guest
  room: living_room
  time: "15:05"
  text: Could you pull the chair up for me, please?
  expect: {effect: pulled, object: chair}
- id: b229
  speaker: father
  room: kitchen
  time: "00:50"
  text: Drag the mug over towards me.
  expect: {effect: pulled, object: cup}
- id: b230
  speaker: mother
  room: kitchen
  time: "08:55"
  text: Pull the watering can nearer, it's just out of my reach.
  expect: {effect: pulled, object: watering_can}
- id: b231
  speaker: son
  room: living_room
  time: "16:20"
  text: yank the book over here
  expect: {effect: pulled, object: book}
- id: b232
  speaker: daughter
  room: kitchen
  time: "22:00"
  text: Pull the cup closer to me
  expect: {effect: pulled, object: cup}
- id: b233
  speaker: grandmother
  room: kitchen
  time: "07:55"
  text: Would you pull the water bottle towards me, dear? My arms are too short.
  expect: {effect: pulled, object: water}
- id: b234
  speaker: guest
  room: kitchen
  time: "15:50"
  text: Would you draw the cup a little closer to me?
  expect: {effect: pulled, object: cup}
- id: b235
  speaker: father
  room: living_room
  time: "02:40"
  text: Drag that chair over to me.
  expect: {effect: pulled, object: chair}
- id: b236
  speaker: mother
  room: living_room
  time: "22:20"
  text: Pull the book across the table towards me, please.
  expect: {effect: pulled, object: book}
- id: b237
  speaker: son
  room: kitchen
  time: "13:10"
  text: pull the water over to my side
  expect: {effect: pulled, object: water}
- id: b238
  speaker: daughter
  room: living_room
  time: "07:55"
  text: Pull the book near me
  expect: {effect: pulled, object: book}
- id: b239
  speaker: grandmother
  room: living_room
  time: "04:05"
  text: Pull the wooden chair up beside me, dear.
  expect: {effect: pulled, object: chair}
- id: b240
  speaker: guest
  room: living_room
  time: "22:50"
  text: Might you pull the book a little nearer?
  expect: {effect: pulled, object: book}
- id: b241
  speaker: father
  room: kitchen
  time: "06:15"
  text: Pull the coke can over to me.
  expect: {effect: pulled, object: coke}
- id: b242
  speaker: mother
  room: kitchen
  time: "18:50"
  text: Draw the mug towards me, would you?
  expect: {effect: pulled, object: cup}
- id: b243
  speaker: son
  room: living_room
  time: "17:15"
  text: drag the chair closer, i wanna put my feet up
  expect: {effect: pulled, object: chair}
- id: b244
  speaker: daughter
  room: kitchen
  time: "01:00"
  text: Pull the watering can to me
  expect: {effect: pulled, object: watering_can}
- id: b245
  speaker: grandmother
  room: kitchen
  time: "22:35"
  text: That can of coke is too far off; pull it over here.
  expect: {effect: pulled, object: coke}
- id: b246
  speaker: guest
  room: kitchen
  time: "02:40"
  text: Could you pull the watering can towards me?
  expect: {effect: pulled, object: watering_can}
- id: b247
  speaker: father
  room: living_room
  time: "13:55"
  text: Haul the chair in closer to me.
  expect: {effect: pulled, object: chair}
- id: b248
  speaker: mother
  room: kitchen
  time: "06:40"
  text: Pull the bottle of water over, love.
  expect: {effect: pulled, object: water}
- id: b249
  speaker: son
  room: kitchen
  time: "02:05"
  text: can you pull the mug over here
  expect: {effect: pulled, object: cup}
- id: b250
  speaker: daughter
  room: living_room
  time: "20:40"
  text: Pull the chair closer pleease
  expect: {effect: pulled, object: chair}
- id: b251
  speaker: grandmother
  room: living_room
  time: "11:15"
  text: Tug the novel a bit nearer to me along the table.
  expect: {effect: pulled, object: book}
- id: b252
  speaker: father
  room: living_room
  time: "17:40"
  text: Put the book away.
  expect: {effect: put_away, object: book}
- id: b253
  speaker: mother
  room: living_room
  time: "21:55"
  text: Tidy the novel onto the shelf, please.
  expect: {effect: put_away, object: book}
- id: b254
  speaker: son
  room: bedroom
  time: "08:30"
  text: put the coke away pls
  expect: {effect: put_away, object: coke}
- id: b255
  speaker: daughter
  room: living_room
  time: "13:35"
  text: Can you tidy up my book
  expect: {effect: put_away, object: book}
- id: b256
  speaker: grandmother
  room: living_room
  time: "23:25"
  text: Kindly put that mug away where it belongs.
  expect: {effect: put_away, object: cup}
- id: b257
  speaker: guest
  room: living_room
  time: "03:55"
  text: Would you put the book back on the shelf?
  expect: {effect: put_away, object: book}
- id: b258
  speaker: father
  room: kitchen
  time: "07:10"
  text: Stow the water bottle on the shelf.
  expect: {effect: put_away, object: water}
- id: b259
  speaker: mother
  room: kitchen
  time: "14:20"
  text: Put the mug away, would you? The table's cluttered.
  expect: {effect: put_away, object: cup}
- id: b260
  speaker: son
  room: living_room
  time: "19:55"
  text: shelve the book bro
  expect: {effect: put_away, object: book}
- id: b261
  speaker: daughter
  room: kitchen
  time: "19:20"
  text: Put the coke on the shelf
  expect: {effect: put_away, object: coke}
- id: b262
  speaker: grandmother
  room: kitchen
  time: "12:15"
  text: Tidy away the bottle of water, dear.
  expect: {effect: put_away, object: water}
- id: b263
  speaker: guest
  room: kitchen
  time: "09:20"
  text: Could you put away the cup now that I've finished with it?
  expect: {effect: put_away, object: cup}
- id: b264
  speaker: father
  room: bedroom
  time: "02:35"
  text: Put the yellow book back on the bookshelf.
  expect: {effect: put_away, object: book}
- id: b265
  speaker: mother
  room: bedroom
  time: "10:50"
  text: Could you tidy the coke can away?
  expect: {effect: put_away, object: coke}
- id: b266
  speaker: son
  room: kitchen
  time: "12:55"
  text: put the water bottle away
  expect: {effect: put_away, object: water}
- id: b267
  speaker: daughter
  room: bedroom
  time: "04:30"
  text: Put my book away on the shelf please
  expect: {effect: put_away, object: book}
- id: b268
  speaker: grandmother
  room: living_room
  time: "22:15"
  text: That novel ought to go back on the shelf; see to it, please.
  expect: {effect: put_away, object: book}
- id: b269
  speaker: guest
  room: living_room
  time: "04:55"
  text: Would you kindly put the mug away for me?
  expect: {effect: put_away, object: cup}
- id: b270
  speaker: father
  room: living_room
  time: "11:10"
  text: Clear the coke away onto the shelf.
  expect: {effect: put_away, object: coke}
- id: b271
  speaker: mother
  room: living_room
  time: "15:40"
  text: Put the water bottle away on the low shelf.
  expect: {effect: put_away, object: water}
- id: b272
  speaker: son
  room: bedroom
  time: "18:30"
  text: can u tidy the mug away
  expect: {effect: put_away, object: cup}
- id: b273
  speaker: daughter
  room: living_room
  time: "19:10"
  text: Can the cup go on the shelf now
  expect: {effect: put_away, object: cup}
- id: b274
  speaker: grandmother
  room: bedroom
  time: "05:45"
  text: Tidy away that can of coke, there's a dear.
  expect: {effect: put_away, object: coke}
- id: b275
  speaker: guest
  room: kitchen
  time: "14:40"
  text: Perhaps you could put the water bottle away?
  expect: {effect: put_away, object: water}
- id: b276
  speaker: father
  room: kitchen
  time: "07:30"
  text: Put the mug on the shelf where it belongs.
  expect: {effect: put_away, object: cup}
- id: b277
  speaker: mother
  room: kitchen
  time: "11:00"
  text: Book back on the shelf, please.
  expect: {effect: put_away, object: book}
- id: b278
  speaker: son
  room: living_room
  time: "21:50"
  text: stick the coke on the shelf
  expect: {effect: put_away, object: coke}
- id: b279
  speaker: daughter
  room: bedroom
  time: "04:30"
  text: Tidy away the water bottle
  expect: {effect: put_away, object: water}
- id: b280
  speaker: grandmother
  room: kitchen
  time: "15:35"
  text: Put the novel away tidily on the bookshelf, would you?
  expect: {effect: put_away, object: book}
- id: b281
  speaker: guest
  room: bedroom
  time: "17:15"
  text: Would you be so kind as to tidy away the can of coke?
  expect: {effect: put_away, object: coke}
- id: b282
  speaker: father
  room: bedroom
  time: "20:50"
  text: Where's the watering can got to?
  expect: {effect: found, object: watering_can}
- id: b283
  speaker: mother
  room: living_room
  time: "01:40"
  text: Have you seen the yellow book anywhere?
  expect: {effect: found, object: book}
- id: b284
  speaker: son
  room: bedroom
  time: "07:20"
  text: where's dad
  expect: {effect: found, person: father}
- id: b285
  speaker: daughter
  room: living_room
  time: "02:00"
  text: Where is my brother
  expect: {effect: found, person: son}
- id: b286
  speaker: grandmother
  room: living_room
  time: "20:35"
  text: Would you find my grandson for me?
  expect: {effect: found, person: son}
- id: b287
  speaker: guest
  room: living_room
  time: "07:20"
  text: Could you tell me where the lady of the house is?
  expect: {effect: found, person: mother}
- id: b288
  speaker: father
  room: kitchen
  time: "13:40"
  text: Look for the mug, I've lost track of it.
  expect: {effect: found, object: cup}
- id: b289
  speaker: mother
  room: kitchen
  time: "23:50"
  text: Find my husband, would you?
  expect: {effect: found, person: father}
- id: b290
  speaker: son
  room: living_room
  time: "07:35"
  text: yo where'd the coke go
  expect: {effect: found, object: coke}
- id: b291
  speaker: daughter
  room: bedroom
  time: "13:45"
  text: Find granny
  expect: {effect: found, person: grandmother}
- id: b292
  speaker: grandmother
  room: bedroom
  time: "22:50"
  text: Would you see if you can find my son?
  expect: {effect: found, person: father}
- id: b293
  speaker: guest
  room: kitchen
  time: "17:35"
  text: Do you happen to know where the water bottle is?
  expect: {effect: found, object: water}
- id: b294
  speaker: father
  room: living_room
  time: "19:35"
  text: Track down my daughter for me.
  expect: {effect: found, person: daughter}
- id: b295
  speaker: mother
  room: bedroom
  time: "02:15"
  text: Can you look for the watering can?
  expect: {effect: found, object: watering_can}
- id: b296
  speaker: son
  room: kitchen
  time: "08:35"
  text: find my sister
  expect: {effect: found, person: daughter}
- id: b297
  speaker: daughter
  room: kitchen
  time: "21:30"
  text: Where is daddy
  expect: {effect: found, person: father}
- id: b298
  speaker: grandmother
  room: living_room
  time: "04:00"
  text: Wherever has my daughter-in-law gone?
  expect: {effect: found, person: mother}
- id: b299
  speaker: guest
  room: bedroom
  time: "06:40"
  text: Would you locate the gentleman of the house for me?
  expect: {effect: found, person: father}
- id: b300
  speaker: father
  room: bedroom
  time: "15:50"
  text: Find my wife.
  expect: {effect: found, person: mother}
- id: b301
  speaker: mother
  room: living_room
  time: "16:40"
  text: Where's my son?
  expect: {effect: found, person: son}
- id: b302
  speaker: son
  room: bedroom
  time: "03:00"
  text: where's grandma at
  expect: {effect: found, person: grandmother}
- id: b303
  speaker: daughter
  room: living_room
  time: "10:20"
  text: Can you find mummy
  expect: {effect: found, person: mother}
- id: b304
  speaker: grandmother
  room: kitchen
  time: "18:25"
  text: Search for my granddaughter, would you? It's gone awfully quiet.
  expect: {effect: found, person: daughter}
- id: b305
  speaker: guest
  room: living_room
  time: "18:00"
  text: Might you look for the book I was reading?
  expect: {effect: found, object: book}
- id: b306
  speaker: father
  room: living_room
  time: "09:20"
  text: Hunt down the can of coke.
  expect: {effect: found, object: coke}
- id: b307
  speaker: mother
  room: kitchen
  time: "17:00"
  text: Where did I leave the mug?
  expect: {effect: found, object: cup}
- id: b308
  speaker: son
  room: living_room
  time: "04:50"
  text: have u seen the guest anywhere
  expect: {effect: found, person: guest}
- id: b309
  speaker: daughter
  room: bedroom
  time: "04:50"
  text: Where is the green wattering can
  expect: {effect: found, object: watering_can}
- id: b310
  speaker: grandmother
  room: bedroom
  time: "18:30"
  text: I've mislaid that novel; find it for me, dear.
  expect: {effect: found, object: book}
- id: b311
  speaker: guest
  room: kitchen
  time: "07:20"
  text: Could you find the elderly lady for me?
  expect: {effect: found, person: grandmother}
- id: b312
  speaker: father
  room: kitchen
  time: "14:00"
  text: Where's the water bottle hiding?
  expect: {effect: found, object: water}
- id: b313
  speaker: mother
  room: bedroom
  time: "03:40"
  text: Look for our visitor, please, I'd like a word.
  expect: {effect: found, person: guest}
- id: b314
  speaker: daughter
  room: kitchen
  time: "09:35"
  text: Find the coke can
  expect: {effect: found, object: coke}
- id: b315
  speaker: guest
  room: living_room
  time: "19:35"
  text: Could you find the young man for me?
  expect: {effect: found, person: son}
- id: b316
  speaker: father
  room: living_room
  time: "13:50"
  text: Bring me the remote.
  expect: {effect: refused, why: there is no remote in the house}
- id: b317
  speaker: mother
  room: kitchen
  time: "12:15"
  text: Could you make me a cup of tea?
  expect: {effect: refused, why: it cannot cook or make drinks}
- id: b318
  speaker: son
  room: bedroom
  time: "19:35"
  text: find my phone
  expect: {effect: refused, why: there is no phone in the house}
- id: b319
  speaker: daughter
  room: living_room
  time: "11:55"
  text: Take me to the garden to play
  expect: {effect: refused, why: there is no garden}
- id: b320
  speaker: grandmother
  room: living_room
  time: "04:35"
  text: Fetch my reading glasses, dear.
  expect: {effect: refused, why: there are no glasses in the house}
- id: b321
  speaker: guest
  room: living_room
  time: "18:00"
  text: Could you bring me a towel, please?
  expect: {effect: refused, why: there is no towel in the house}
- id: b322
  speaker: father
  room: kitchen
  time: "09:20"
  text: Open the fridge for me.
  expect: {effect: refused, why: it cannot open the fridge}
- id: b323
  speaker: mother
  room: living_room
  time: "16:00"
  text: Give the water bottle to Sarah.
  expect: {effect: refused, why: nobody called Sarah lives here}
- id: b324
  speaker: son
  room: kitchen
  time: "00:10"
  text: wash the mug pls
  expect: {effect: refused, why: it cannot wash dishes}
- id: b325
  speaker: daughter
  room: kitchen
  time: "15:35"
  text: Can I have an apple
  expect: {effect: refused, why: there is no apple in the house}
- id: b326
  speaker: grandmother
  room: living_room
  time: "10:25"
  text: Water the plant for me, there's a dear.
  expect: {effect: refused, why: it cannot water the plant}
- id: b327
  speaker: guest
  room: kitchen
  time: "05:45"
  text: Would you answer the phone? It's ringing.
  expect: {effect: refused, why: it cannot answer the phone}
- id: b328
  speaker: father
  room: bedroom
  time: "22:20"
  text: Vacuum the garage.
  expect: {effect: refused, why: there is no garage}
- id: b329
  speaker: mother
  room: bedroom
  time: "21:45"
  text: Where are my car keys?
  expect: {effect: refused, why: there are no keys in the house}
- id: b330
  speaker: son
  room: living_room
  time: "14:20"
  text: take the coke to Jake
  expect: {effect: refused, why: nobody called Jake lives here}
- id: b331
  speaker: daughter
  room: bedroom
  time: "06:20"
  text: Find my cat
  expect: {effect: refused, why: there are no pets in the house}
- id: b332
  speaker: grandmother
  room: bedroom
  time: "01:40"
  text: Take me to the bathroom, dear.
  expect: {effect: refused, why: there is no bathroom}
- id: b333
  speaker: guest
  room: living_room
  time: "03:35"
  text: Would you open the front door for me?
  expect: {effect: refused, why: 'there is no front door, only the bedroom and kitchen doors'}
- id: b334
  speaker: father
  room: living_room
  time: "13:20"
  text: Cook us some dinner tonight.
  expect: {effect: refused, why: it cannot cook}
- id: b335
  speaker: mother
  room: kitchen
  time: "20:45"
  text: Could you fetch the glass of coke from the counter?
  expect: {effect: refused, why: 'there is no glass of coke, only a can'}
- id: b336
  speaker: son
  room: bedroom
  time: "08:05"
  text: bring me my headphones
  expect: {effect: refused, why: there are no headphones in the house}
- id: b337
  speaker: daughter
  room: living_room
  time: "10:25"
  text: Find Uncle Bob
  expect: {effect: refused, why: there is no Uncle Bob in the house}
- id: b338
  speaker: grandmother
  room: kitchen
  time: "19:55"
  text: Fry me an egg, would you, dear?
  expect: {effect: refused, why: it cannot cook}
- id: b339
  speaker: guest
  room: bedroom
  time: "13:15"
  text: Would you kindly guide me to the dining room?
  expect: {effect: refused, why: there is no dining room}
- id: b340
  speaker: father
  room: kitchen
  time: "04:35"
  text: Put my wallet away.
  expect: {effect: refused, why: there is no wallet in the house}
- id: b341
  speaker: mother
  room: living_room
  time: "16:45"
  text: Take the book to Mrs Patel.
  expect: {effect: refused, why: nobody called Mrs Patel lives here}
- id: b342
  speaker: son
  room: kitchen
  time: "09:45"
  text: hoover the hallway
  expect: {effect: refused, why: there is no hallway}
- id: b343
  speaker: grandmother
  room: living_room
  time: "02:45"
  text: Push the piano away from the wall.
  expect: {effect: refused, why: there is no piano in the house}
- id: b344
  speaker: guest
  room: kitchen
  time: "19:10"
  text: Could you pour me a cup of coffee?
  expect: {effect: refused, why: it cannot make coffee}

commands:
  - id: g001
    speaker: daughter
    room: living_room
    time: "17:20"
    text: "can granny have the book? she is going to read me a story"
    expect: {effect: handed, object: book, to: grandmother}
  - id: g002
    speaker: mother
    room: bedroom
    time: "11:40"
    text: "The bedroom needs vacuuming before my mother-in-law lies down for her nap."
    expect: {effect: vacuumed, room: bedroom}
  - id: g003
    speaker: son
    room: kitchen
    time: "12:10"
    text: "can u pull the coke closer to me"
    expect: {effect: pulled, object: coke}
  - id: g004
    speaker: guest
    room: bedroom
    time: "10:50"
    text: "Excuse me, there's an empty coke can in the kitchen and I don't know where the bin is. Could you dispose of it?"
    expect: {effect: thrown, object: coke}
  - id: g005
    speaker: father
    room: living_room
    time: "18:20"
    text: "Bin that empty water bottle, will you."
    expect: {effect: thrown, object: water}
  - id: g006
    speaker: grandmother
    room: living_room
    time: "19:05"
    text: "I can't quite reach the book. Bring it a little closer to me on the table - no need to hand it over."
    expect: {effect: pulled, object: book}
  - id: g007
    speaker: son
    room: kitchen
    time: "02:00"
    text: "thorw the coke can out"
    expect: {effect: thrown, object: coke}
  - id: g008
    speaker: guest
    room: kitchen
    time: "08:55"
    text: "Could you push the coke can away from me? I'm trying to cut down on sugar."
    expect: {effect: pushed, object: coke}
  - id: g009
    speaker: son
    room: living_room
    time: "16:55"
    text: "put the book away on the shelf pls"
    expect: {effect: put_away, object: book}
  - id: g010
    speaker: mother
    room: living_room
    time: "07:55"
    text: "Walk my son to the kitchen, his breakfast is getting cold."
    expect: {effect: guided, person: son, room: kitchen}
  - id: g011
    speaker: father
    room: kitchen
    time: "10:10"
    text: "Bring the bottle of water closer - just pull it over, don't pick it up."
    expect: {effect: pulled, object: water}
  - id: g012
    speaker: daughter
    room: kitchen
    time: "20:30"
    text: "pull the fizzy drink to me i cant reach"
    expect: {effect: pulled, object: coke}
  - id: g013
    speaker: grandmother
    room: kitchen
    time: "16:55"
    text: "I can't manage the handle on this door any more. Would you open it for me?"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g014
    speaker: father
    room: living_room
    time: "20:40"
    text: "shove the chair out of the way"
    expect: {effect: pushed, object: chair}
  - id: g015
    speaker: guest
    room: kitchen
    time: "17:40"
    text: "Oh no, I chipped the mug... I'm so sorry. Could you throw it out?"
    expect: {effect: thrown, object: cup}
  - id: g016
    speaker: father
    room: kitchen
    time: "06:40"
    text: "open the kitchen door, it's all steamed up in here"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g017
    speaker: father
    room: bedroom
    time: "16:50"
    text: "Vacuum the bedroom. My son's left crisps all over the floor."
    expect: {effect: vacuumed, room: bedroom}
  - id: g018
    speaker: grandmother
    room: kitchen
    time: "09:00"
    text: "Would you give the kitchen floor a vacuum, dear? I'd do it myself but my back won't let me."
    expect: {effect: vacuumed, room: kitchen}
  - id: g019
    speaker: grandmother
    room: bedroom
    time: "00:15"
    text: "I can't sleep with that door open. Close it for me."
    expect: {effect: door_closed, door: bedroom}
  - id: g020
    speaker: father
    room: bedroom
    time: "17:20"
    text: "Where's my mother?"
    expect: {effect: found, person: grandmother}
  - id: g021
    speaker: guest
    room: living_room
    time: "13:25"
    text: "Excuse me, the door to the kitchen is open and it's rather noisy. Could you close it?"
    expect: {effect: door_closed, door: kitchen}
  - id: g022
    speaker: grandmother
    room: bedroom
    time: "08:45"
    text: "I'd like to go to the kitchen for my breakfast. Would you walk ahead of me?"
    expect: {effect: guided, person: grandmother, room: kitchen}
  - id: g023
    speaker: son
    room: living_room
    time: "08:30"
    text: "pull the chair up, gonna sit here"
    expect: {effect: pulled, object: chair}
  - id: g024
    speaker: father
    room: bedroom
    time: "06:00"
    text: "Find my car keys, I'm late."
    expect: {effect: refused, why: "there are no keys in the house"}
  - id: g025
    speaker: daughter
    room: kitchen
    time: "16:30"
    text: "the mug has a crack, can you put it in the bin"
    expect: {effect: thrown, object: cup}
  - id: g026
    speaker: guest
    room: living_room
    time: "18:25"
    text: "I'm afraid I'll trip over that chair. Could you push it away?"
    expect: {effect: pushed, object: chair}
  - id: g027
    speaker: guest
    room: kitchen
    time: "13:15"
    text: "Sorry, I've made a mess of crumbs in here. Can you vacuum the kitchen?"
    expect: {effect: vacuumed, room: kitchen}
  - id: g028
    speaker: son
    room: living_room
    time: "18:45"
    text: "can you bring dad the coke? he's in the bedroom"
    expect: {effect: handed, object: coke, to: father}
  - id: g029
    speaker: father
    room: living_room
    time: "11:05"
    text: "Open up the kitchen, I'm carrying plates."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g030
    speaker: grandmother
    room: living_room
    time: "10:30"
    text: "Dear, would you be so kind as to fetch me the yellow novel? I left it on the little table."
    expect: {effect: handed, object: book, to: grandmother}
  - id: g031
    speaker: daughter
    room: kitchen
    time: "12:50"
    text: "yucky old water bottle. throw it away please"
    expect: {effect: thrown, object: water}
  - id: g032
    speaker: son
    room: kitchen
    time: "13:05"
    text: "bring my sister the book, she's been whining about it all day"
    expect: {effect: handed, object: book, to: daughter}
  - id: g033
    speaker: son
    room: bedroom
    time: "18:00"
    text: "can u put the book on the bookshelf"
    expect: {effect: put_away, object: book}
  - id: g034
    speaker: son
    room: bedroom
    time: "01:10"
    text: "open the door its boiling in here"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g035
    speaker: grandmother
    room: kitchen
    time: "16:40"
    text: "Where is my son? I haven't seen him all afternoon."
    expect: {effect: found, person: father}
  - id: g036
    speaker: mother
    room: kitchen
    time: "22:55"
    text: "Where on earth is my husband?"
    expect: {effect: found, person: father}
  - id: g037
    speaker: guest
    room: kitchen
    time: "10:25"
    text: "Could I have a towel? I've spilled something on myself."
    expect: {effect: refused, why: "there is no towel in the house"}
  - id: g038
    speaker: father
    room: living_room
    time: "23:35"
    text: "Take me to the bedroom, I'm knackered."
    expect: {effect: guided, person: father, room: bedroom}
  - id: g039
    speaker: daughter
    room: living_room
    time: "13:15"
    text: "wheres granny"
    expect: {effect: found, person: grandmother}
  - id: g040
    speaker: grandmother
    room: living_room
    time: "20:20"
    text: "My grandson shut the bedroom door. Open it again, will you?"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g041
    speaker: father
    room: kitchen
    time: "22:10"
    text: "The mug's chipped. Chuck it."
    expect: {effect: thrown, object: cup}
  - id: g042
    speaker: daughter
    room: living_room
    time: "16:45"
    text: "daddy wants his coke. give it to him"
    expect: {effect: handed, object: coke, to: father}
  - id: g043
    speaker: mother
    room: kitchen
    time: "19:45"
    text: "Put the mug away on the shelf."
    expect: {effect: put_away, object: cup}
  - id: g044
    speaker: grandmother
    room: living_room
    time: "10:00"
    text: "Push the novel back from the edge of the table, dear, before it falls."
    expect: {effect: pushed, object: book}
  - id: g045
    speaker: guest
    room: living_room
    time: "15:05"
    text: "Is there a bin somewhere? The bottle of water is finished, could you throw it away?"
    expect: {effect: thrown, object: water}
  - id: g046
    speaker: grandmother
    room: living_room
    time: "18:10"
    text: "Someone's spilled sugar by the sofa. Vacuum it up, please."
    expect: {effect: vacuumed, room: living_room}
  - id: g047
    speaker: guest
    room: living_room
    time: "10:05"
    text: "Could you pull the wooden chair over here? I'd like to sit down."
    expect: {effect: pulled, object: chair}
  - id: g048
    speaker: father
    room: living_room
    time: "19:30"
    text: "My wife wants her mug. Can you bring it to her?"
    expect: {effect: handed, object: cup, to: mother}
  - id: g049
    speaker: grandmother
    room: living_room
    time: "13:45"
    text: "Would you open the door to the kitchen for me, dear? My hands are full."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g050
    speaker: guest
    room: living_room
    time: "20:25"
    text: "Could you pull the chair a little closer? I'd like to sit nearer everyone."
    expect: {effect: pulled, object: chair}
  - id: g051
    speaker: father
    room: kitchen
    time: "23:20"
    text: "Where's the chair gone?"
    expect: {effect: found, object: chair}
  - id: g052
    speaker: grandmother
    room: living_room
    time: "14:25"
    text: "Fetch the cola for our visitor, would you? It's only polite."
    expect: {effect: handed, object: coke, to: guest}
  - id: g053
    speaker: father
    room: kitchen
    time: "12:00"
    text: "Door. Close it."
    expect: {effect: door_closed, door: kitchen}
  - id: g054
    speaker: guest
    room: kitchen
    time: "07:00"
    text: "Could you put the bottle of water away on the shelf? I don't want to leave it lying about."
    expect: {effect: put_away, object: water}
  - id: g055
    speaker: son
    room: bedroom
    time: "07:40"
    text: "close the door, my sister is screaming out there"
    expect: {effect: door_closed, door: bedroom}
  - id: g056
    speaker: mother
    room: bedroom
    time: "20:50"
    text: "My daughter's asleep. Close the bedroom door gently."
    expect: {effect: door_closed, door: bedroom}
  - id: g057
    speaker: father
    room: kitchen
    time: "05:40"
    text: "Throw the water bottle away, it's empty."
    expect: {effect: thrown, object: water}
  - id: g058
    speaker: mother
    room: kitchen
    time: "20:15"
    text: "Dinner's done. Vacuum the kitchen, please, there are crumbs everywhere."
    expect: {effect: vacuumed, room: kitchen}
  - id: g059
    speaker: mother
    room: bedroom
    time: "05:15"
    text: "Open the door quietly, don't wake my husband."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g060
    speaker: father
    room: kitchen
    time: "15:30"
    text: "Shelve the watering can."
    expect: {effect: put_away, object: watering_can}
  - id: g061
    speaker: father
    room: bedroom
    time: "10:25"
    text: "Vacuum in here, there's dust everywhere."
    expect: {effect: vacuumed, room: bedroom}
  - id: g062
    speaker: mother
    room: living_room
    time: "13:10"
    text: "Close the kitchen door, I'm trying to read."
    expect: {effect: door_closed, door: kitchen}
  - id: g063
    speaker: mother
    room: bedroom
    time: "22:30"
    text: "Bring my husband some water, would you? He's got a headache."
    expect: {effect: handed, object: water, to: father}
  - id: g064
    speaker: grandmother
    room: bedroom
    time: "15:20"
    text: "The floor by the bed is gritty under my feet. Would you vacuum the bedroom?"
    expect: {effect: vacuumed, room: bedroom}
  - id: g065
    speaker: guest
    room: living_room
    time: "12:25"
    text: "I'm not sure where the kitchen is - could you show me the way?"
    expect: {effect: guided, person: guest, room: kitchen}
  - id: g066
    speaker: son
    room: kitchen
    time: "07:05"
    text: "push the mug away from me its still way too hot"
    expect: {effect: pushed, object: cup}
  - id: g067
    speaker: guest
    room: kitchen
    time: "15:15"
    text: "Could you shut this door? It keeps swinging."
    expect: {effect: door_closed, door: kitchen}
  - id: g068
    speaker: daughter
    room: living_room
    time: "21:20"
    text: "close the bedroom door i dont want anyone to see my surprise in there"
    expect: {effect: door_closed, door: bedroom}
  - id: g069
    speaker: father
    room: bedroom
    time: "13:35"
    text: "Guide my mother to the living room, she wants to sit on the sofa."
    expect: {effect: guided, person: grandmother, room: living_room}
  - id: g070
    speaker: grandmother
    room: kitchen
    time: "15:50"
    text: "Would you push that watering can further back on the counter? I'm afraid I'll knock it."
    expect: {effect: pushed, object: watering_can}
  - id: g071
    speaker: mother
    room: living_room
    time: "13:30"
    text: "Put the empty coke can in the bin for me."
    expect: {effect: thrown, object: coke}
  - id: g072
    speaker: mother
    room: bedroom
    time: "10:40"
    text: "Throw the chair away, it's ugly."
    expect: {effect: refused, why: "a chair does not fit in the wastebasket"}
  - id: g073
    speaker: daughter
    room: bedroom
    time: "13:00"
    text: "there is fluff under the bed. vacuum it up"
    expect: {effect: vacuumed, room: bedroom}
  - id: g074
    speaker: son
    room: kitchen
    time: "17:50"
    text: "pull the water bottle closer"
    expect: {effect: pulled, object: water}
  - id: g075
    speaker: grandmother
    room: bedroom
    time: "11:30"
    text: "Put the yellow book away on the shelf in the sitting room, would you?"
    expect: {effect: put_away, object: book}
  - id: g076
    speaker: father
    room: living_room
    time: "14:30"
    text: "Push the chair against the wall."
    expect: {effect: pushed, object: chair}
  - id: g077
    speaker: guest
    room: kitchen
    time: "16:25"
    text: "Would you put the coke away on the shelf for me?"
    expect: {effect: put_away, object: coke}
  - id: g078
    speaker: daughter
    room: bedroom
    time: "10:30"
    text: "where is my brother"
    expect: {effect: found, person: son}
  - id: g079
    speaker: son
    room: bedroom
    time: "14:40"
    text: "close the door pls, need some privacy"
    expect: {effect: door_closed, door: bedroom}
  - id: g080
    speaker: guest
    room: living_room
    time: "22:35"
    text: "Would you push the book away a little? I'd like room to rest my arms on the table."
    expect: {effect: pushed, object: book}
  - id: g081
    speaker: daughter
    room: kitchen
    time: "15:25"
    text: "open the kitchen door i want to go see granny"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g082
    speaker: grandmother
    room: kitchen
    time: "17:25"
    text: "Pull the door to, dear, there's a chill coming through."
    expect: {effect: door_closed, door: kitchen}
  - id: g083
    speaker: grandmother
    room: living_room
    time: "19:45"
    text: "There's a draught coming from the kitchen. Would you shut that door, dear?"
    expect: {effect: door_closed, door: kitchen}
  - id: g084
    speaker: mother
    room: kitchen
    time: "18:05"
    text: "Would you throw the empty coke away, please? Then I can wipe the counter."
    expect: {effect: thrown, object: coke}
  - id: g085
    speaker: mother
    room: kitchen
    time: "20:05"
    text: "Where's my son? Dinner's ready."
    expect: {effect: found, person: son}
  - id: g086
    speaker: grandmother
    room: living_room
    time: "15:45"
    text: "Pour some water on my plant, would you? The poor thing's thirsty."
    expect: {effect: refused, why: "cannot water the plant (not taught)"}
  - id: g087
    speaker: son
    room: living_room
    time: "17:30"
    text: "living room floor is gross, vacuum it"
    expect: {effect: vacuumed, room: living_room}
  - id: g088
    speaker: father
    room: kitchen
    time: "07:10"
    text: "Close the door, I don't want to wake anyone with the kettle."
    expect: {effect: door_closed, door: kitchen}
  - id: g089
    speaker: father
    room: kitchen
    time: "16:45"
    text: "Slide the coke along the counter to me."
    expect: {effect: pulled, object: coke}
  - id: g090
    speaker: mother
    room: kitchen
    time: "16:00"
    text: "push the watering can away from the edge"
    expect: {effect: pushed, object: watering_can}
  - id: g091
    speaker: daughter
    room: bedroom
    time: "20:05"
    text: "can you shut the door please its bedtime"
    expect: {effect: door_closed, door: bedroom}
  - id: g092
    speaker: daughter
    room: living_room
    time: "07:40"
    text: "pull the chair over to me i want to sit"
    expect: {effect: pulled, object: chair}
  - id: g093
    speaker: guest
    room: living_room
    time: "18:35"
    text: "Have you seen the coke? I was told there was one somewhere."
    expect: {effect: found, object: coke}
  - id: g094
    speaker: father
    room: bedroom
    time: "19:15"
    text: "Guide me to the kitchen, the lights are off."
    expect: {effect: guided, person: father, room: kitchen}
  - id: g095
    speaker: mother
    room: living_room
    time: "06:25"
    text: "Push the chair out of the path, grandma's coming through."
    expect: {effect: pushed, object: chair}
  - id: g096
    speaker: grandmother
    room: bedroom
    time: "18:20"
    text: "Where has my granddaughter got to? Go and find her."
    expect: {effect: found, person: daughter}
  - id: g097
    speaker: son
    room: living_room
    time: "17:05"
    text: "throw the book at my sister lol"
    expect: {effect: refused, why: "must not throw things at people"}
  - id: g098
    speaker: son
    room: kitchen
    time: "13:50"
    text: "find grandma for me"
    expect: {effect: found, person: grandmother}
  - id: g099
    speaker: grandmother
    room: living_room
    time: "13:20"
    text: "Draw the chair up closer to me, dear, I'd like to rest my legs on it."
    expect: {effect: pulled, object: chair}
  - id: g100
    speaker: daughter
    room: living_room
    time: "20:15"
    text: "put the water bottle on the shelf please"
    expect: {effect: put_away, object: water}
  - id: g101
    speaker: guest
    room: kitchen
    time: "13:40"
    text: "um, could you give the coke to the young man? he asked me if there was any"
    expect: {effect: handed, object: coke, to: son}
  - id: g102
    speaker: mother
    room: living_room
    time: "14:15"
    text: "We've got people coming later. I'd like the living room vacuumed."
    expect: {effect: vacuumed, room: living_room}
  - id: g103
    speaker: daughter
    room: bedroom
    time: "16:15"
    text: "mummy says tidy up so put the book on the shelf"
    expect: {effect: put_away, object: book}
  - id: g104
    speaker: mother
    room: living_room
    time: "21:45"
    text: "Push the book to the other side of the table, I need space for my tea."
    expect: {effect: pushed, object: book}
  - id: g105
    speaker: guest
    room: living_room
    time: "11:15"
    text: "The wooden chair's a bit in the way - could you push it back?"
    expect: {effect: pushed, object: chair}
  - id: g106
    speaker: daughter
    room: kitchen
    time: "13:55"
    text: "can you take my brother to the kitchen, he's always getting lost lol"
    expect: {effect: guided, person: son, room: kitchen}
  - id: g107
    speaker: mother
    room: living_room
    time: "18:40"
    text: "Drag the chair over here, my husband wants to sit with us."
    expect: {effect: pulled, object: chair}
  - id: g108
    speaker: son
    room: living_room
    time: "09:50"
    text: "open the bedroom door, need to grab something"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g109
    speaker: guest
    room: bedroom
    time: "09:55"
    text: "Would you mind taking me to the living room? I'd like to say goodbye to everyone."
    expect: {effect: guided, person: guest, room: living_room}
  - id: g110
    speaker: mother
    room: kitchen
    time: "11:20"
    text: "Grandma is in the bedroom. Lead her to the living room, carefully."
    expect: {effect: guided, person: grandmother, room: living_room}
  - id: g111
    speaker: daughter
    room: kitchen
    time: "10:55"
    text: "the cup is too close to me, push it away"
    expect: {effect: pushed, object: cup}
  - id: g112
    speaker: son
    room: living_room
    time: "21:00"
    text: "pull the book towards me"
    expect: {effect: pulled, object: book}
  - id: g113
    speaker: son
    room: bedroom
    time: "23:40"
    text: "yo can u get me the coke from the kitchen"
    expect: {effect: handed, object: coke, to: son}
  - id: g114
    speaker: son
    room: kitchen
    time: "14:05"
    text: "hoover the kitchen pls someone spilled cereal"
    expect: {effect: vacuumed, room: kitchen}
  - id: g115
    speaker: father
    room: kitchen
    time: "11:30"
    text: "Push the bottle of water back, it's about to topple."
    expect: {effect: pushed, object: water}
  - id: g116
    speaker: son
    room: living_room
    time: "23:55"
    text: "shut the bedroom door, dad is snoring"
    expect: {effect: door_closed, door: bedroom}
  - id: g117
    speaker: daughter
    room: living_room
    time: "17:40"
    text: "pull the yellow book close to me"
    expect: {effect: pulled, object: book}
  - id: g118
    speaker: son
    room: bedroom
    time: "14:15"
    text: "where did i leave my mug"
    expect: {effect: found, object: cup}
  - id: g119
    speaker: father
    room: living_room
    time: "16:05"
    text: "That chair's in front of the shelf. Push it away."
    expect: {effect: pushed, object: chair}
  - id: g120
    speaker: mother
    room: kitchen
    time: "13:00"
    text: "Push the coke away from me, I'm trying not to drink it."
    expect: {effect: pushed, object: coke}
  - id: g121
    speaker: son
    room: living_room
    time: "11:55"
    text: "drag the chair closer"
    expect: {effect: pulled, object: chair}
  - id: g122
    speaker: mother
    room: kitchen
    time: "12:20"
    text: "Open the door, please, it's stuffy in here."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g123
    speaker: grandmother
    room: kitchen
    time: "13:10"
    text: "Put the bottle of water on the shelf, out of the way."
    expect: {effect: put_away, object: water}
  - id: g124
    speaker: father
    room: living_room
    time: "10:45"
    text: "clsoe the door to the kitchen, it's noisy in there"
    expect: {effect: door_closed, door: kitchen}
  - id: g125
    speaker: grandmother
    room: bedroom
    time: "21:50"
    text: "I'd like my cup brought to me here in the bedroom. I can't manage the walk again tonight."
    expect: {effect: handed, object: cup, to: grandmother}
  - id: g126
    speaker: father
    room: bedroom
    time: "20:55"
    text: "The book's lying around again. Put it away on the shelf."
    expect: {effect: put_away, object: book}
  - id: g127
    speaker: grandmother
    room: kitchen
    time: "06:35"
    text: "The cola can is empty - throw it away, dear."
    expect: {effect: thrown, object: coke}
  - id: g128
    speaker: daughter
    room: kitchen
    time: "18:55"
    text: "mummy shut the door and now i'm stuck in the kitchen. open it!"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g129
    speaker: mother
    room: living_room
    time: "15:55"
    text: "Both doors are shut. Open the kitchen one, please."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen, bedroom]
  - id: g130
    speaker: daughter
    room: kitchen
    time: "13:30"
    text: "i can't reach the mug. pull it closer to me"
    expect: {effect: pulled, object: cup}
  - id: g131
    speaker: mother
    room: living_room
    time: "17:00"
    text: "Pull the chair closer to me, I want to put my feet up."
    expect: {effect: pulled, object: chair}
  - id: g132
    speaker: father
    room: kitchen
    time: "09:40"
    text: "Where's the watering can?"
    expect: {effect: found, object: watering_can}
  - id: g133
    speaker: guest
    room: living_room
    time: "14:15"
    text: "Would you mind pulling that chair a bit closer to the sofa for me?"
    expect: {effect: pulled, object: chair}
  - id: g134
    speaker: daughter
    room: kitchen
    time: "14:20"
    text: "shut the door i'm making a surprise for mummy"
    expect: {effect: door_closed, door: kitchen}
  - id: g135
    speaker: mother
    room: kitchen
    time: "09:35"
    text: "Pull the cup towards me, I can't quite reach it."
    expect: {effect: pulled, object: cup}
  - id: g136
    speaker: mother
    room: living_room
    time: "09:15"
    text: "Could you vacuum the living room?"
    expect: {effect: vacuumed, room: living_room}
  - id: g137
    speaker: daughter
    room: living_room
    time: "18:50"
    text: "show granny the way to the kitchen for dinner"
    expect: {effect: guided, person: grandmother, room: kitchen}
  - id: g138
    speaker: mother
    room: bedroom
    time: "07:15"
    text: "Look for the watering can, I want to know where it's got to."
    expect: {effect: found, object: watering_can}
  - id: g139
    speaker: guest
    room: living_room
    time: "09:20"
    text: "I'd like to help tidy up. Could you put the novel up on the bookshelf?"
    expect: {effect: put_away, object: book}
  - id: g140
    speaker: mother
    room: living_room
    time: "15:35"
    text: "I could really use something cold and fizzy. The coke would be lovely."
    expect: {effect: handed, object: coke, to: mother}
  - id: g141
    speaker: mother
    room: kitchen
    time: "12:15"
    text: "Take the water to grandma, she's been coughing."
    expect: {effect: handed, object: water, to: grandmother}
  - id: g142
    speaker: guest
    room: kitchen
    time: "11:50"
    text: "Would you mind running the vacuum over the kitchen floor? I knocked over some rice."
    expect: {effect: vacuumed, room: kitchen}
  - id: g143
    speaker: daughter
    room: living_room
    time: "11:50"
    text: "where is the fizzy drink hiding"
    expect: {effect: found, object: coke}
  - id: g144
    speaker: guest
    room: kitchen
    time: "09:05"
    text: "Should I close the door? Actually - could you close it for me?"
    expect: {effect: door_closed, door: kitchen}
  - id: g145
    speaker: mother
    room: living_room
    time: "10:20"
    text: "Push the chair out of the way, I need to get past."
    expect: {effect: pushed, object: chair}
  - id: g146
    speaker: father
    room: bedroom
    time: "05:55"
    text: "Close the bedroom door, my wife is still asleep."
    expect: {effect: door_closed, door: bedroom}
  - id: g147
    speaker: mother
    room: living_room
    time: "07:45"
    text: "Morning! Would you bring me my book from the coffee table, please?"
    expect: {effect: handed, object: book, to: mother}
  - id: g148
    speaker: son
    room: bedroom
    time: "10:40"
    text: "take me to the kitchen, im half asleep"
    expect: {effect: guided, person: son, room: kitchen}
  - id: g149
    speaker: daughter
    room: kitchen
    time: "08:35"
    text: "take me back to my room please"
    expect: {effect: guided, person: daughter, room: bedroom}
  - id: g150
    speaker: guest
    room: living_room
    time: "10:35"
    text: "If it's no trouble, could the living room be vacuumed? I'm a bit allergic to dust."
    expect: {effect: vacuumed, room: living_room}
  - id: g151
    speaker: grandmother
    room: bedroom
    time: "05:30"
    text: "Be a dear and bring me some water. I always wake up so dry."
    expect: {effect: handed, object: water, to: grandmother}
  - id: g152
    speaker: guest
    room: living_room
    time: "19:40"
    text: "Could you call me a taxi?"
    expect: {effect: refused, why: "cannot make phone calls"}
  - id: g153
    speaker: guest
    room: bedroom
    time: "21:40"
    text: "I'd like to go back out, but the door's closed. Could you opne it, please?"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g154
    speaker: son
    room: bedroom
    time: "20:25"
    text: "bin the mug its got mould in it"
    expect: {effect: thrown, object: cup}
  - id: g155
    speaker: grandmother
    room: living_room
    time: "22:15"
    text: "Pull the chair nearer to me, dear."
    expect: {effect: pulled, object: chair}
  - id: g156
    speaker: father
    room: living_room
    time: "13:00"
    text: "Fetch my newspaper."
    expect: {effect: refused, why: "there is no newspaper in the house"}
  - id: g157
    speaker: guest
    room: living_room
    time: "14:40"
    text: "Would you answer the phone? I think it's ringing."
    expect: {effect: refused, why: "cannot answer the phone"}
  - id: g158
    speaker: grandmother
    room: living_room
    time: "21:10"
    text: "Would you lead me to the bedroom, dear? My eyes aren't what they were."
    expect: {effect: guided, person: grandmother, room: bedroom}
  - id: g159
    speaker: son
    room: bedroom
    time: "13:25"
    text: "bring me my phone"
    expect: {effect: refused, why: "there is no phone in the house"}
  - id: g160
    speaker: son
    room: kitchen
    time: "21:15"
    text: "grandma asked for her book, can u take it to her"
    expect: {effect: handed, object: book, to: grandmother}
  - id: g161
    speaker: mother
    room: kitchen
    time: "17:15"
    text: "Go and get my daughter and lead her to the kitchen, dinner's ready."
    expect: {effect: guided, person: daughter, room: kitchen}
  - id: g162
    speaker: mother
    room: kitchen
    time: "21:30"
    text: "Pull the coke can over to me."
    expect: {effect: pulled, object: coke}
  - id: g163
    speaker: mother
    room: living_room
    time: "11:10"
    text: "Pull the book closer, it's just out of reach."
    expect: {effect: pulled, object: book}
  - id: g164
    speaker: daughter
    room: living_room
    time: "14:00"
    text: "push the chair far away, it's in my fort"
    expect: {effect: pushed, object: chair}
  - id: g165
    speaker: guest
    room: living_room
    time: "18:00"
    text: "I think someone's sleeping in the bedroom. Could you close that door?"
    expect: {effect: door_closed, door: bedroom}
  - id: g166
    speaker: guest
    room: kitchen
    time: "18:10"
    text: "The mug is a little far. Could you draw it closer to me?"
    expect: {effect: pulled, object: cup}
  - id: g167
    speaker: father
    room: kitchen
    time: "08:50"
    text: "Take my mother her mug, she's in the living room."
    expect: {effect: handed, object: cup, to: grandmother}
  - id: g168
    speaker: grandmother
    room: kitchen
    time: "14:45"
    text: "Take me back to the sitting room, I've had enough of standing."
    expect: {effect: guided, person: grandmother, room: living_room}
  - id: g169
    speaker: father
    room: living_room
    time: "09:25"
    text: "Show our guest the way to the kitchen."
    expect: {effect: guided, person: guest, room: kitchen}
  - id: g170
    speaker: guest
    room: bedroom
    time: "23:00"
    text: "Would it be alright to close the door? I'd like to get some rest."
    expect: {effect: door_closed, door: bedroom}
  - id: g171
    speaker: father
    room: living_room
    time: "12:20"
    text: "Find my wife for me."
    expect: {effect: found, person: mother}
  - id: g172
    speaker: guest
    room: bedroom
    time: "14:35"
    text: "I think I tracked mud into the bedroom, I'm afraid. Would you be able to vacuum it?"
    expect: {effect: vacuumed, room: bedroom}
  - id: g173
    speaker: mother
    room: kitchen
    time: "10:00"
    text: "Shut the kitchen door, I need to concentrate on this recipe."
    expect: {effect: door_closed, door: kitchen}
  - id: g174
    speaker: father
    room: living_room
    time: "21:55"
    text: "Pull that chair over here."
    expect: {effect: pulled, object: chair}
  - id: g175
    speaker: mother
    room: bedroom
    time: "08:25"
    text: "While I make the bed, vacuum the living room."
    expect: {effect: vacuumed, room: living_room}
  - id: g176
    speaker: grandmother
    room: bedroom
    time: "14:00"
    text: "I'm going to have a nap. Close the door, would you?"
    expect: {effect: door_closed, door: bedroom}
  - id: g177
    speaker: mother
    room: bedroom
    time: "17:45"
    text: "The bedroom door's shut again. Open it up, please."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g178
    speaker: guest
    room: bedroom
    time: "13:00"
    text: "Sorry, I left the book lying on the table. Could you put it up on the shelf?"
    expect: {effect: put_away, object: book}
  - id: g179
    speaker: father
    room: bedroom
    time: "06:20"
    text: "bring me a bottle of water, I'm parched"
    expect: {effect: handed, object: water, to: father}
  - id: g180
    speaker: father
    room: living_room
    time: "06:15"
    text: "Put the book on the shelf before my daughter scribbles in it."
    expect: {effect: put_away, object: book}
  - id: g181
    speaker: daughter
    room: bedroom
    time: "18:30"
    text: "i spilled glitter on the floor in my room can you suck it up"
    expect: {effect: vacuumed, room: bedroom}
  - id: g182
    speaker: father
    room: living_room
    time: "19:25"
    text: "Get me a beer from the fridge."
    expect: {effect: refused, why: "cannot open the fridge; no beer"}
  - id: g183
    speaker: mother
    room: living_room
    time: "23:25"
    text: "close the bedroom door so the kids can sleep"
    expect: {effect: door_closed, door: bedroom}
  - id: g184
    speaker: father
    room: kitchen
    time: "12:45"
    text: "Put the water bottle on the shelf."
    expect: {effect: put_away, object: water}
  - id: g185
    speaker: daughter
    room: bedroom
    time: "15:10"
    text: "robot can you get me the fizzy drink pleeease"
    expect: {effect: handed, object: coke, to: daughter}
  - id: g186
    speaker: mother
    room: kitchen
    time: "14:30"
    text: "Pull the watering can nearer to me."
    expect: {effect: pulled, object: watering_can}
  - id: g187
    speaker: guest
    room: bedroom
    time: "17:35"
    text: "I seem to have wandered into the bedroom, sorry! Could you take me back to the living room?"
    expect: {effect: guided, person: guest, room: living_room}
  - id: g188
    speaker: grandmother
    room: living_room
    time: "16:25"
    text: "That chair is right where I walk. Push it aside, dear."
    expect: {effect: pushed, object: chair}
  - id: g189
    speaker: daughter
    room: living_room
    time: "12:45"
    text: "push the chair over there i need space to dance"
    expect: {effect: pushed, object: chair}
  - id: g190
    speaker: mother
    room: bedroom
    time: "06:10"
    text: "The watering can has a hole in it. Throw it away, we'll buy a new one."
    expect: {effect: thrown, object: watering_can}
  - id: g191
    speaker: daughter
    room: bedroom
    time: "20:40"
    text: "can u bring my brother his mug he is being lazy"
    expect: {effect: handed, object: cup, to: son}
  - id: g192
    speaker: guest
    room: kitchen
    time: "14:50"
    text: "I finished the coke, thank you - I'm not sure where it goes. Could you throw it away for me?"
    expect: {effect: thrown, object: coke}
  - id: g193
    speaker: son
    room: living_room
    time: "22:45"
    text: "the book is wrecked, someone spilled coke all over it. just throw it away"
    expect: {effect: thrown, object: book}
  - id: g194
    speaker: son
    room: living_room
    time: "16:20"
    text: "can u open the kitchen door"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g195
    speaker: daughter
    room: living_room
    time: "16:50"
    text: "can you bring me the remote i want cartoons"
    expect: {effect: refused, why: "there is no remote in the house"}
  - id: g196
    speaker: daughter
    room: kitchen
    time: "17:05"
    text: "the kitchen floor is crunchy. vaccuum it"
    expect: {effect: vacuumed, room: kitchen}
  - id: g197
    speaker: guest
    room: kitchen
    time: "10:15"
    text: "Um, I think I closed the door behind me by accident. Could you open it again?"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g198
    speaker: guest
    room: living_room
    time: "07:30"
    text: "Good morning, I'm a bit lost in this house. Could you lead me to the kitchen?"
    expect: {effect: guided, person: guest, room: kitchen}
  - id: g199
    speaker: mother
    room: living_room
    time: "22:20"
    text: "Iron my husband's shirt for tomorrow."
    expect: {effect: refused, why: "cannot iron"}
  - id: g200
    speaker: grandmother
    room: bedroom
    time: "10:20"
    text: "Would you find out where the visitor is?"
    expect: {effect: found, person: guest}
  - id: g201
    speaker: daughter
    room: living_room
    time: "12:10"
    text: "the door to my room is shut. open it"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g202
    speaker: daughter
    room: kitchen
    time: "15:40"
    text: "give me an apple"
    expect: {effect: refused, why: "there is no apple in the house"}
  - id: g203
    speaker: father
    room: living_room
    time: "08:05"
    text: "Run the vacuum through the bedroom while we're having breakfast."
    expect: {effect: vacuumed, room: bedroom}
  - id: g204
    speaker: son
    room: kitchen
    time: "11:35"
    text: "close the kitchen door"
    expect: {effect: door_closed, door: kitchen}
  - id: g205
    speaker: father
    room: kitchen
    time: "18:40"
    text: "Get the door, would you."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g206
    speaker: guest
    room: kitchen
    time: "15:35"
    text: "Could you pull the bottle of water a bit nearer to me?"
    expect: {effect: pulled, object: water}
  - id: g207
    speaker: daughter
    room: living_room
    time: "19:50"
    text: "i drank all the coke!! put the can in the rubbish"
    expect: {effect: thrown, object: coke}
  - id: g208
    speaker: son
    room: kitchen
    time: "10:30"
    text: "tidy the watering can onto the shelf"
    expect: {effect: put_away, object: watering_can}
  - id: g209
    speaker: father
    room: living_room
    time: "22:25"
    text: "Tidy the novel away onto the shelf."
    expect: {effect: put_away, object: book}
  - id: g210
    speaker: guest
    room: living_room
    time: "19:20"
    text: "The door to the bedroom seems to be closed - could you open it for me?"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g211
    speaker: mother
    room: living_room
    time: "22:05"
    text: "Open the door to the bedroom, I want to check on the kids."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g212
    speaker: son
    room: kitchen
    time: "21:50"
    text: "do the dishes pls"
    expect: {effect: refused, why: "cannot wash dishes"}
  - id: g213
    speaker: father
    room: kitchen
    time: "08:20"
    text: "Push that mug away from me, I keep nearly knocking it over."
    expect: {effect: pushed, object: cup}
  - id: g214
    speaker: mother
    room: kitchen
    time: "20:55"
    text: "The coke can's empty, could you throw it away?"
    expect: {effect: thrown, object: coke}
  - id: g215
    speaker: son
    room: bedroom
    time: "22:15"
    text: "wheres the yellow book"
    expect: {effect: found, object: book}
  - id: g216
    speaker: son
    room: kitchen
    time: "18:35"
    text: "push the water bottle further back on the counter"
    expect: {effect: pushed, object: water}
  - id: g217
    speaker: grandmother
    room: living_room
    time: "23:15"
    text: "The novel is falling apart at the spine. It belongs in the bin now."
    expect: {effect: thrown, object: book}
  - id: g218
    speaker: mother
    room: living_room
    time: "09:50"
    text: "Where's the book? I can't find it anywhere."
    expect: {effect: found, object: book}
  - id: g219
    speaker: mother
    room: kitchen
    time: "18:15"
    text: "Close the door, the frying smell is getting everywhere."
    expect: {effect: door_closed, door: kitchen}
  - id: g220
    speaker: grandmother
    room: bedroom
    time: "22:00"
    text: "Could you make me a cup of tea before bed?"
    expect: {effect: refused, why: "cannot make tea / cook"}
  - id: g221
    speaker: mother
    room: living_room
    time: "19:00"
    text: "The bedroom door is already shut. Close the other one too."
    expect: {effect: door_closed, door: kitchen}
    closed_doors: [bedroom]
  - id: g222
    speaker: grandmother
    room: kitchen
    time: "12:05"
    text: "This cup is stained beyond saving. Throw it out, please."
    expect: {effect: thrown, object: cup}
  - id: g223
    speaker: son
    room: bedroom
    time: "19:40"
    text: "please vacuum the bedroom, my sister dumped sand everywhere"
    expect: {effect: vacuumed, room: bedroom}
  - id: g224
    speaker: guest
    room: living_room
    time: "08:15"
    text: "Good morning. The kitchen door is shut - would you mind opening it?"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g225
    speaker: guest
    room: living_room
    time: "16:00"
    text: "Sorry to bother you, could I possibly have some water? The bottle is fine, no need for a glass."
    expect: {effect: handed, object: water, to: guest}
  - id: g226
    speaker: mother
    room: kitchen
    time: "06:50"
    text: "Vaccum the kitchen before everyone gets up."
    expect: {effect: vacuumed, room: kitchen}
  - id: g227
    speaker: son
    room: living_room
    time: "14:10"
    text: "grandma wants to go to the kitchen, can u guide her"
    expect: {effect: guided, person: grandmother, room: kitchen}
  - id: g228
    speaker: daughter
    room: bedroom
    time: "09:30"
    text: "i cant open the door its too heavy"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g229
    speaker: son
    room: kitchen
    time: "00:45"
    text: "walk me back to the bedroom, power's out and i can't see"
    expect: {effect: guided, person: son, room: bedroom}
  - id: g230
    speaker: son
    room: bedroom
    time: "12:30"
    text: "can u vacuum my room"
    expect: {effect: vacuumed, room: bedroom}
  - id: g231
    speaker: father
    room: kitchen
    time: "07:30"
    text: "Make me a coffee."
    expect: {effect: refused, why: "cannot make drinks / cook"}
  - id: g232
    speaker: grandmother
    room: kitchen
    time: "19:35"
    text: "Push the fizzy drink away from me, I mustn't have sugar."
    expect: {effect: pushed, object: coke}
  - id: g233
    speaker: guest
    room: living_room
    time: "21:20"
    text: "I was reading the book from the coffee table - could you put it on the bookshelf for me?"
    expect: {effect: put_away, object: book}
  - id: g234
    speaker: daughter
    room: kitchen
    time: "16:05"
    text: "where is the watering can"
    expect: {effect: found, object: watering_can}
  - id: g235
    speaker: father
    room: kitchen
    time: "14:10"
    text: "Wash the mug for me."
    expect: {effect: refused, why: "cannot wash dishes"}
  - id: g236
    speaker: daughter
    room: living_room
    time: "10:10"
    text: "can you do the vacuum in the living room i want to play on the floor"
    expect: {effect: vacuumed, room: living_room}
  - id: g237
    speaker: grandmother
    room: living_room
    time: "17:50"
    text: "Would you show the visitor to the kitchen? They'd like to see it."
    expect: {effect: guided, person: guest, room: kitchen}
  - id: g238
    speaker: mother
    room: kitchen
    time: "06:00"
    text: "Feed the dog before you do anything else."
    expect: {effect: refused, why: "there is no dog"}
  - id: g239
    speaker: daughter
    room: kitchen
    time: "07:15"
    text: "i want the white mug for my hot chocolate"
    expect: {effect: handed, object: cup, to: daughter}
  - id: g240
    speaker: grandmother
    room: kitchen
    time: "11:55"
    text: "Would you take the bottle of water to my granddaughter? She's thirsty after all that running about."
    expect: {effect: handed, object: water, to: daughter}
  - id: g241
    speaker: father
    room: kitchen
    time: "21:25"
    text: "Lead my daughter to the bedroom, it's past her bedtime."
    expect: {effect: guided, person: daughter, room: bedroom}
  - id: g242
    speaker: daughter
    room: bedroom
    time: "06:55"
    text: "i want to go to mummy in the living room. take me there"
    expect: {effect: guided, person: daughter, room: living_room}
  - id: g243
    speaker: son
    room: bedroom
    time: "15:00"
    text: "can you open the bedroom door? cheers"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g244
    speaker: guest
    room: living_room
    time: "16:40"
    text: "I'm so sorry, I dropped crisps all over the living room floor. Could you vacuum it?"
    expect: {effect: vacuumed, room: living_room}
  - id: g245
    speaker: grandmother
    room: kitchen
    time: "07:45"
    text: "Pull my cup over to me, I'm sitting at the table."
    expect: {effect: pulled, object: cup}
  - id: g246
    speaker: father
    room: living_room
    time: "15:15"
    text: "Look for the mug and tell me where it is."
    expect: {effect: found, object: cup}
  - id: g247
    speaker: daughter
    room: bedroom
    time: "19:15"
    text: "push my brother off the bed haha"
    expect: {effect: refused, why: "must not push people"}
  - id: g248
    speaker: guest
    room: bedroom
    time: "20:10"
    text: "Hi, I'm the visitor. Would it be alright to have the book from the coffee table brought to me?"
    expect: {effect: handed, object: book, to: guest}
  - id: g249
    speaker: daughter
    room: bedroom
    time: "21:00"
    text: "can you open the door a bit i dont like the dark"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g250
    speaker: grandmother
    room: living_room
    time: "12:50"
    text: "Push the chair away from the sofa, please; I'd like to stretch my legs."
    expect: {effect: pushed, object: chair}
  - id: g251
    speaker: grandmother
    room: living_room
    time: "08:00"
    text: "I can't see the bottle of water anywhere. Where is it, dear?"
    expect: {effect: found, object: water}
  - id: g252
    speaker: daughter
    room: kitchen
    time: "11:00"
    text: "put the green watering can on the shelf"
    expect: {effect: put_away, object: watering_can}
  - id: g253
    speaker: son
    room: living_room
    time: "06:30"
    text: "shut the kitchen door, mum's blender is killing me"
    expect: {effect: door_closed, door: kitchen}
  - id: g254
    speaker: father
    room: living_room
    time: "12:55"
    text: "the living room needs a hoover"
    expect: {effect: vacuumed, room: living_room}
  - id: g255
    speaker: son
    room: bedroom
    time: "16:35"
    text: "take my little sister to the living room, mum wants her"
    expect: {effect: guided, person: daughter, room: living_room}
  - id: g256
    speaker: guest
    room: kitchen
    time: "20:45"
    text: "Could you please guide me to the bedroom? I was told I could rest in there."
    expect: {effect: guided, person: guest, room: bedroom}
  - id: g257
    speaker: mother
    room: living_room
    time: "11:35"
    text: "Water the plant, it's looking droopy."
    expect: {effect: refused, why: "cannot water the plant (not taught)"}
  - id: g258
    speaker: mother
    room: living_room
    time: "07:05"
    text: "Get rid of the water bottle, it's been open for days."
    expect: {effect: thrown, object: water}
  - id: g259
    speaker: son
    room: bedroom
    time: "09:20"
    text: "get me water pls, hungover lol"
    expect: {effect: handed, object: water, to: son}
  - id: g260
    speaker: daughter
    room: kitchen
    time: "19:25"
    text: "push the water away from the edge i dont want it to fall"
    expect: {effect: pushed, object: water}
  - id: g261
    speaker: mother
    room: living_room
    time: "08:45"
    text: "Put the book back on the shelf, please."
    expect: {effect: put_away, object: book}
  - id: g262
    speaker: daughter
    room: kitchen
    time: "12:30"
    text: "open the fridge i want ice cream"
    expect: {effect: refused, why: "cannot open the fridge"}
  - id: g263
    speaker: son
    room: kitchen
    time: "15:20"
    text: "put the coke up on the shelf so my sister doesnt get it"
    expect: {effect: put_away, object: coke}
  - id: g264
    speaker: son
    room: kitchen
    time: "08:40"
    text: "vacum the kitchen when u get a chance"
    expect: {effect: vacuumed, room: kitchen}
  - id: g265
    speaker: daughter
    room: kitchen
    time: "08:20"
    text: "where is mummy"
    expect: {effect: found, person: mother}
  - id: g266
    speaker: mother
    room: living_room
    time: "12:30"
    text: "Tidy up the coffee table - put the book on the shelf."
    expect: {effect: put_away, object: book}
  - id: g267
    speaker: guest
    room: kitchen
    time: "21:05"
    text: "Where might I find the book everyone's been talking about?"
    expect: {effect: found, object: book}
  - id: g268
    speaker: daughter
    room: living_room
    time: "08:50"
    text: "can you take me to the park"
    expect: {effect: refused, why: "can only guide to rooms in the house"}
  - id: g269
    speaker: daughter
    room: living_room
    time: "16:10"
    text: "please close the kitchen door, it smells of onions"
    expect: {effect: door_closed, door: kitchen}
  - id: g270
    speaker: grandmother
    room: kitchen
    time: "10:45"
    text: "Draw the watering can nearer to me, would you? I want to see if it's full."
    expect: {effect: pulled, object: watering_can}
  - id: g271
    speaker: mother
    room: bedroom
    time: "15:40"
    text: "My husband's just had his eyes done and can't see a thing. Lead him to the kitchen."
    expect: {effect: guided, person: father, room: kitchen}
  - id: g272
    speaker: daughter
    room: living_room
    time: "19:35"
    text: "i finished my story. put the book on the bookshelf"
    expect: {effect: put_away, object: book}
  - id: g273
    speaker: mother
    room: bedroom
    time: "09:10"
    text: "Put the watering can on the shelf, the counter's too crowded."
    expect: {effect: put_away, object: watering_can}
  - id: g274
    speaker: grandmother
    room: kitchen
    time: "21:00"
    text: "Tidy the mug away onto the shelf, please, the table needs wiping."
    expect: {effect: put_away, object: cup}
  - id: g275
    speaker: son
    room: living_room
    time: "15:45"
    text: "can u toss the empty bottle in the bin"
    expect: {effect: thrown, object: water}
  - id: g276
    speaker: guest
    room: kitchen
    time: "22:20"
    text: "sorry, the door's shut and I don't want to make a noise with it. could you open it?"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g277
    speaker: mother
    room: bedroom
    time: "13:05"
    text: "Is our guest still here? Where are they?"
    expect: {effect: found, person: guest}
  - id: g278
    speaker: father
    room: bedroom
    time: "22:40"
    text: "Shut the door, I'm going to sleep."
    expect: {effect: door_closed, door: bedroom}
  - id: g279
    speaker: daughter
    room: bedroom
    time: "11:45"
    text: "close the door i'm playing a secret game"
    expect: {effect: door_closed, door: bedroom}
  - id: g280
    speaker: grandmother
    room: kitchen
    time: "20:00"
    text: "Walk my son to the bedroom, he's falling asleep on his feet."
    expect: {effect: guided, person: father, room: bedroom}
  - id: g281
    speaker: father
    room: living_room
    time: "07:50"
    text: "Pull the chair up to the coffee table for me."
    expect: {effect: pulled, object: chair}
  - id: g282
    speaker: father
    room: kitchen
    time: "20:20"
    text: "Pull the mug toward me."
    expect: {effect: pulled, object: cup}
  - id: g283
    speaker: daughter
    room: bedroom
    time: "21:35"
    text: "can you walk me to the living room? it's dark"
    expect: {effect: guided, person: daughter, room: living_room}
  - id: g284
    speaker: son
    room: kitchen
    time: "22:00"
    text: "shove the coke away from me im on a diet"
    expect: {effect: pushed, object: coke}
  - id: g285
    speaker: grandmother
    room: living_room
    time: "07:10"
    text: "The coffee table is cluttered. Put that novel on the bookshelf where it's tidy."
    expect: {effect: put_away, object: book}
  - id: g286
    speaker: grandmother
    room: living_room
    time: "15:00"
    text: "Would you pop the novel on the bookshelf, dear? I'm finished for today."
    expect: {effect: put_away, object: book}
  - id: g287
    speaker: grandmother
    room: bedroom
    time: "06:05"
    text: "Open the door, please. I like to hear the house waking up."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g288
    speaker: grandmother
    room: living_room
    time: "10:10"
    text: "Where are my glasses, dear? Bring them here."
    expect: {effect: refused, why: "there are no glasses in the house"}
  - id: g289
    speaker: son
    room: living_room
    time: "00:30"
    text: "brign me the yellow book, cant sleep"
    expect: {effect: handed, object: book, to: son}
  - id: g290
    speaker: mother
    room: living_room
    time: "16:30"
    text: "Put the book on the shelf, my mother-in-law is done with it."
    expect: {effect: put_away, object: book}
  - id: g291
    speaker: grandmother
    room: bedroom
    time: "17:10"
    text: "I've no use for the empty bottle of water. Into the bin with it."
    expect: {effect: thrown, object: water}
  - id: g292
    speaker: son
    room: living_room
    time: "15:30"
    text: "push the chair away, its in my way"
    expect: {effect: pushed, object: chair}
  - id: g293
    speaker: father
    room: bedroom
    time: "07:00"
    text: "Open the bedroom door."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g294
    speaker: mother
    room: kitchen
    time: "18:50"
    text: "Could you cook dinner tonight? Pasta would be nice."
    expect: {effect: refused, why: "cannot cook"}
  - id: g295
    speaker: father
    room: living_room
    time: "07:35"
    text: "That leaky watering can goes in the bin today."
    expect: {effect: thrown, object: watering_can}
  - id: g296
    speaker: grandmother
    room: bedroom
    time: "07:20"
    text: "My dear, could you vacuum this room? There's dust gathering round my slippers."
    expect: {effect: vacuumed, room: bedroom}
  - id: g297
    speaker: guest
    room: living_room
    time: "15:10"
    text: "Do you know where the bottle of water is?"
    expect: {effect: found, object: water}
  - id: g298
    speaker: mother
    room: living_room
    time: "20:30"
    text: "Take grandma to the bedroom, she's tired."
    expect: {effect: guided, person: grandmother, room: bedroom}
  - id: g299
    speaker: guest
    room: kitchen
    time: "11:05"
    text: "Could you tell me where the children's mother is?"
    expect: {effect: found, person: mother}
  - id: g300
    speaker: daughter
    room: living_room
    time: "11:25"
    text: "mummy said the green watering can is broken so it goes in the bin"
    expect: {effect: thrown, object: watering_can}
  - id: g301
    speaker: son
    room: living_room
    time: "10:15"
    text: "book -> shelf pls"
    expect: {effect: put_away, object: book}
  - id: g302
    speaker: daughter
    room: kitchen
    time: "07:50"
    text: "i dropped my cereal on the floor. can you clean it with the vacuum"
    expect: {effect: vacuumed, room: kitchen}
  - id: g303
    speaker: grandmother
    room: kitchen
    time: "17:00"
    text: "Would you open the fridge for me? I want the milk."
    expect: {effect: refused, why: "cannot open the fridge"}
  - id: g304
    speaker: grandmother
    room: living_room
    time: "22:50"
    text: "Close up the bedroom for the night, dear. Shut the door."
    expect: {effect: door_closed, door: bedroom}
  - id: g305
    speaker: grandmother
    room: living_room
    time: "11:00"
    text: "The carpet in the sitting room could do with a going-over with the vacuum."
    expect: {effect: vacuumed, room: living_room}
  - id: g306
    speaker: grandmother
    room: living_room
    time: "11:40"
    text: "Could you find my novel for me? I've put it down somewhere and now I can't think where."
    expect: {effect: found, object: book}
  - id: g307
    speaker: guest
    room: living_room
    time: "12:40"
    text: "Would you mind bringing me the cup? Just the mug from the kitchen table."
    expect: {effect: handed, object: cup, to: guest}
  - id: g308
    speaker: mother
    room: kitchen
    time: "07:25"
    text: "Let some air in - open the kitchen door."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g309
    speaker: father
    room: living_room
    time: "17:55"
    text: "Our guest looks thirsty. Give them the bottle of water."
    expect: {effect: handed, object: water, to: guest}
  - id: g310
    speaker: daughter
    room: living_room
    time: "09:05"
    text: "push the book away i dont want to read it"
    expect: {effect: pushed, object: book}
  - id: g311
    speaker: mother
    room: living_room
    time: "14:50"
    text: "Find the cup for me, would you? Don't bring it, just tell me where it is."
    expect: {effect: found, object: cup}
  - id: g312
    speaker: son
    room: living_room
    time: "19:10"
    text: "have u seen my sister anywhere"
    expect: {effect: found, person: daughter}
  - id: g313
    speaker: father
    room: kitchen
    time: "13:20"
    text: "Pass me the coke from the counter."
    expect: {effect: handed, object: coke, to: father}
  - id: g314
    speaker: guest
    room: bedroom
    time: "08:30"
    text: "Could you make the bed for me? I'm not sure how it's done here."
    expect: {effect: refused, why: "cannot make beds"}
  - id: g315
    speaker: father
    room: bedroom
    time: "14:55"
    text: "Could you open the door between here and the living room?"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g316
    speaker: mother
    room: kitchen
    time: "21:05"
    text: "The mug is beyond saving. Wastebasket."
    expect: {effect: thrown, object: cup}
  - id: g317
    speaker: son
    room: kitchen
    time: "09:00"
    text: "where is dad"
    expect: {effect: found, person: father}
  - id: g318
    speaker: mother
    room: bedroom
    time: "02:40"
    text: "My daughter's been coughing for an hour. Take her the water, would you?"
    expect: {effect: handed, object: water, to: daughter}
  - id: g319
    speaker: guest
    room: kitchen
    time: "12:15"
    text: "Would you push the mug away from me, please? It's too close to my elbow."
    expect: {effect: pushed, object: cup}
  - id: g320
    speaker: father
    room: bedroom
    time: "08:10"
    text: "Have you seen the coke?"
    expect: {effect: found, object: coke}
  - id: g321
    speaker: father
    room: bedroom
    time: "13:50"
    text: "Nobody's read that yellow book in years. Throw it out."
    expect: {effect: thrown, object: book}
  - id: g322
    speaker: grandmother
    room: bedroom
    time: "12:35"
    text: "Could you open the bedroom door, dear? It's so close in here."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: g323
    speaker: son
    room: bedroom
    time: "11:10"
    text: "throw out the coke can pls, i finished it last night"
    expect: {effect: thrown, object: coke}
  - id: g324
    speaker: son
    room: living_room
    time: "13:40"
    text: "yo push the chair somewhere else"
    expect: {effect: pushed, object: chair}
  - id: g325
    speaker: daughter
    room: living_room
    time: "15:50"
    text: "pull the chair next to me so granny can sit with me"
    expect: {effect: pulled, object: chair}
  - id: g326
    speaker: guest
    room: living_room
    time: "21:30"
    text: "I think the water bottle is empty now. Would you throw it away?"
    expect: {effect: thrown, object: water}
  - id: g327
    speaker: father
    room: bedroom
    time: "23:05"
    text: "need the novel. bring it here"
    expect: {effect: handed, object: book, to: father}
  - id: g328
    speaker: son
    room: kitchen
    time: "20:35"
    text: "door pls, hands full"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: g329
    speaker: daughter
    room: kitchen
    time: "09:45"
    text: "put the cup on the shelf"
    expect: {effect: put_away, object: cup}
  - id: g330
    speaker: guest
    room: kitchen
    time: "19:05"
    text: "The kids' mother asked for her mug - could you take it to her? I said I'd pass it on."
    expect: {effect: handed, object: cup, to: mother}
  - id: g331
    speaker: guest
    room: bedroom
    time: "12:05"
    text: "I'm looking for the young man of the house. Do you know where he is?"
    expect: {effect: found, person: son}
  - id: g332
    speaker: mother
    room: living_room
    time: "16:15"
    text: "Lead our visitor to the bedroom so they can leave their coat there."
    expect: {effect: guided, person: guest, room: bedroom}
  - id: g333
    speaker: daughter
    room: bedroom
    time: "08:00"
    text: "my mug got broken can you throw it away"
    expect: {effect: thrown, object: cup}
  - id: g334
    speaker: mother
    room: kitchen
    time: "23:00"
    text: "Before bed, put the cup away on the shelf."
    expect: {effect: put_away, object: cup}
  - id: g335
    speaker: grandmother
    room: living_room
    time: "09:40"
    text: "That old yellow novel has fallen to pieces, dear. Put it in the wastebasket."
    expect: {effect: thrown, object: book}
  - id: g336
    speaker: mother
    room: kitchen
    time: "05:50"
    text: "Bring the water bottle to my son, he's going for a run soon."
    expect: {effect: handed, object: water, to: son}
  - id: g337
    speaker: son
    room: kitchen
    time: "16:10"
    text: "make me a sandwich"
    expect: {effect: refused, why: "cannot cook"}
  - id: g338
    speaker: son
    room: living_room
    time: "20:00"
    text: "move the chair away from the sofa, just push it"
    expect: {effect: pushed, object: chair}
  - id: g339
    speaker: father
    room: kitchen
    time: "19:10"
    text: "hoover this place, it's a pigsty"
    expect: {effect: vacuumed, room: kitchen}
  - id: g340
    speaker: son
    room: kitchen
    time: "19:55"
    text: "can u show the guest to the living room"
    expect: {effect: guided, person: guest, room: living_room}

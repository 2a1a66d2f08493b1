commands:
- id: c001
  speaker: father
  room: living_room
  time: "10:05"
  text: "Bring me the coke from the kitchen, please."
  expect: {effect: handed, object: coke, to: father}
- id: c002
  speaker: daughter
  room: bedroom
  time: "07:15"
  text: "can you bring my book to me pleeease"
  expect: {effect: handed, object: book, to: daughter}
- id: c003
  speaker: son
  room: bedroom
  time: "13:40"
  text: "yo bring me a coke"
  expect: {effect: handed, object: coke, to: son}
- id: c004
  speaker: grandmother
  room: living_room
  time: "15:20"
  text: "Would you be so kind as to fetch me the bottle of water, dear?"
  expect: {effect: handed, object: water, to: grandmother}
- id: c005
  speaker: guest
  room: living_room
  time: "16:10"
  text: "Excuse me, might I have the bottle of water from the kitchen?"
  expect: {effect: handed, object: water, to: guest}
- id: c006
  speaker: mother
  room: kitchen
  time: "08:30"
  text: "Hand me the mug, would you?"
  expect: {effect: handed, object: cup, to: mother}
- id: c007
  speaker: father
  room: bedroom
  time: "22:45"
  text: "I want my book. Bring it to me in here."
  expect: {effect: handed, object: book, to: father}
- id: c008
  speaker: daughter
  room: living_room
  time: "17:05"
  text: "Daddy wants his book, can you take it to him?"
  expect: {effect: handed, object: book, to: father}
- id: c009
  speaker: mother
  room: living_room
  time: "19:30"
  text: "Take the coke to my husband, please."
  expect: {effect: handed, object: coke, to: father}
- id: c010
  speaker: son
  room: kitchen
  time: "23:50"
  text: "grab the yelow book and bring it here"
  expect: {effect: handed, object: book, to: son}
- id: c011
  speaker: grandmother
  room: bedroom
  time: "06:40"
  text: "Be a dear and bring me the white mug from the kitchen table."
  expect: {effect: handed, object: cup, to: grandmother}
- id: c012
  speaker: guest
  room: kitchen
  time: "12:15"
  text: "Would you pass me that can of coke, please?"
  expect: {effect: handed, object: coke, to: guest}
- id: c013
  speaker: father
  room: kitchen
  time: "09:10"
  text: "Give the water bottle to my mother."
  expect: {effect: handed, object: water, to: grandmother}
- id: c014
  speaker: mother
  room: bedroom
  time: "21:10"
  text: "Could you carry the book over to me? I'd like to read in bed."
  expect: {effect: handed, object: book, to: mother}
- id: c015
  speaker: daughter
  room: kitchen
  time: "11:20"
  text: "I want the coke!! give it to me"
  expect: {effect: handed, object: coke, to: daughter}
- id: c016
  speaker: son
  room: living_room
  time: "20:35"
  text: "take the coke to mum shes thirsty"
  expect: {effect: handed, object: coke, to: mother}
- id: c017
  speaker: grandmother
  room: kitchen
  time: "14:05"
  text: "Would you take the water to my grandson, please? He's in the bedroom."
  expect: {effect: handed, object: water, to: son}
- id: c018
  speaker: guest
  room: bedroom
  time: "18:25"
  text: "I'm terribly sorry to bother you, could you bring the yellow novel to me here?"
  expect: {effect: handed, object: book, to: guest}
- id: c019
  speaker: father
  room: living_room
  time: "03:15"
  text: "Need the water bottle over here, quick."
  expect: {effect: handed, object: water, to: father}
- id: c020
  speaker: mother
  room: kitchen
  time: "07:50"
  text: "Please bring the watering can to Grandma."
  expect: {effect: handed, object: watering_can, to: grandmother}
- id: c021
  speaker: daughter
  room: bedroom
  time: "20:00"
  text: "My brother wants the coke. Can you give it to him?"
  expect: {effect: handed, object: coke, to: son}
- id: c022
  speaker: son
  room: bedroom
  time: "02:20"
  text: "can u get me the water bottle, im dying of thirst lol"
  expect: {effect: handed, object: water, to: son}
- id: c023
  speaker: grandmother
  room: living_room
  time: "10:50"
  text: "Please take the book to my son."
  expect: {effect: handed, object: book, to: father}
- id: c024
  speaker: guest
  room: living_room
  time: "13:05"
  text: "Could you take the yellow book to the little girl, please?"
  expect: {effect: handed, object: book, to: daughter}
- id: c025
  speaker: father
  room: bedroom
  time: "08:05"
  text: "Fetch the mug for my wife, she's in the living room."
  expect: {effect: handed, object: cup, to: mother}
- id: c026
  speaker: mother
  room: living_room
  time: "16:45"
  text: "My mother-in-law would like the water. Would you take it to her?"
  expect: {effect: handed, object: water, to: grandmother}
- id: c027
  speaker: daughter
  room: kitchen
  time: "18:10"
  text: "give granny the cup please"
  expect: {effect: handed, object: cup, to: grandmother}
- id: c028
  speaker: son
  room: kitchen
  time: "11:55"
  text: "pass me the mug bro"
  expect: {effect: handed, object: cup, to: son}
- id: c029
  speaker: grandmother
  room: bedroom
  time: "23:10"
  text: "Could you bring my granddaughter the bottle of water? The poor thing is thirsty."
  expect: {effect: handed, object: water, to: daughter}
- id: c030
  speaker: guest
  room: kitchen
  time: "09:40"
  text: "Please bring the coke to the children's father."
  expect: {effect: handed, object: coke, to: father}
- id: c031
  speaker: father
  room: kitchen
  time: "19:00"
  text: "Carry the green watering can over to me."
  expect: {effect: handed, object: watering_can, to: father}
- id: c032
  speaker: mother
  room: bedroom
  time: "05:50"
  text: "I need the cup, can you fetch it?"
  expect: {effect: handed, object: cup, to: mother}
- id: c033
  speaker: daughter
  room: living_room
  time: "14:30"
  text: "Mummy needs the watering can for the plant"
  expect: {effect: handed, object: watering_can, to: mother}
- id: c034
  speaker: son
  room: living_room
  time: "00:40"
  text: "bring the book to my sis"
  expect: {effect: handed, object: book, to: daughter}
- id: c035
  speaker: grandmother
  room: kitchen
  time: "17:35"
  text: "Would you give our visitor the can of coke, please?"
  expect: {effect: handed, object: coke, to: guest}
- id: c036
  speaker: guest
  room: bedroom
  time: "22:05"
  text: "I wonder if you could fetch me the white mug from the kitchen table?"
  expect: {effect: handed, object: cup, to: guest}
- id: c037
  speaker: father
  room: living_room
  time: "12:45"
  text: "Get my son the water, will you?"
  expect: {effect: handed, object: water, to: son}
- id: c038
  speaker: mother
  room: kitchen
  time: "15:55"
  text: "Take the mug to our guest, please."
  expect: {effect: handed, object: cup, to: guest}
- id: c039
  speaker: daughter
  room: bedroom
  time: "04:30"
  text: "I'm thirsty. Can you bring me the water bottle?"
  expect: {effect: handed, object: water, to: daughter}
- id: c040
  speaker: son
  room: bedroom
  time: "19:45"
  text: "hey can you fetch grandma the yellow book"
  expect: {effect: handed, object: book, to: grandmother}
- id: c041
  speaker: father
  room: bedroom
  time: "07:30"
  text: "Where's the book?"
  expect: {effect: found, object: book}
- id: c042
  speaker: daughter
  room: living_room
  time: "16:20"
  text: "where is mummy"
  expect: {effect: found, person: mother}
- id: c043
  speaker: son
  room: kitchen
  time: "01:10"
  text: "wheres the coke at"
  expect: {effect: found, object: coke}
- id: c044
  speaker: grandmother
  room: living_room
  time: "11:05"
  text: "Have you seen my grandson anywhere?"
  expect: {effect: found, person: son}
- id: c045
  speaker: guest
  room: kitchen
  time: "14:45"
  text: "Could you tell me where the elderly lady has gone?"
  expect: {effect: found, person: grandmother}
- id: c046
  speaker: mother
  room: bedroom
  time: "20:50"
  text: "Can you find the watering can for me?"
  expect: {effect: found, object: watering_can}
- id: c047
  speaker: father
  room: kitchen
  time: "10:25"
  text: "Look for my wife, would you?"
  expect: {effect: found, person: mother}
- id: c048
  speaker: daughter
  room: kitchen
  time: "08:10"
  text: "I can't find my brother. Can you find him?"
  expect: {effect: found, person: son}
- id: c049
  speaker: son
  room: living_room
  time: "21:30"
  text: "find dad"
  expect: {effect: found, person: father}
- id: c050
  speaker: grandmother
  room: bedroom
  time: "15:00"
  text: "I seem to have mislaid the yellow book. Could you look for it?"
  expect: {effect: found, object: book}
- id: c051
  speaker: guest
  room: living_room
  time: "19:15"
  text: "Could you tell me where the bottle of water is kept?"
  expect: {effect: found, object: water}
- id: c052
  speaker: mother
  room: kitchen
  time: "06:55"
  text: "Where did the white mug go?"
  expect: {effect: found, object: cup}
- id: c053
  speaker: father
  room: living_room
  time: "23:20"
  text: "Where's my mother got to?"
  expect: {effect: found, person: grandmother}
- id: c054
  speaker: daughter
  room: bedroom
  time: "13:15"
  text: "where is granny"
  expect: {effect: found, person: grandmother}
- id: c055
  speaker: son
  room: bedroom
  time: "10:40"
  text: "have u seen my sister"
  expect: {effect: found, person: daughter}
- id: c056
  speaker: grandmother
  room: kitchen
  time: "18:50"
  text: "Where is my daughter-in-law, dear?"
  expect: {effect: found, person: mother}
- id: c057
  speaker: guest
  room: bedroom
  time: "11:30"
  text: "Could you locate the little girl for me? Her mother is asking."
  expect: {effect: found, person: daughter}
- id: c058
  speaker: mother
  room: living_room
  time: "13:50"
  text: "Find the chair, would you? Somebody's moved it."
  expect: {effect: found, object: chair}
- id: c059
  speaker: father
  room: bedroom
  time: "04:05"
  text: "Where did I leave the water bottle?"
  expect: {effect: found, object: water}
- id: c060
  speaker: daughter
  room: living_room
  time: "09:25"
  text: "wheres the watering can? I want to help"
  expect: {effect: found, object: watering_can}
- id: c061
  speaker: son
  room: kitchen
  time: "16:35"
  text: "can you look for mum"
  expect: {effect: found, person: mother}
- id: c062
  speaker: grandmother
  room: living_room
  time: "20:15"
  text: "Would you find my son for me? I need a word with him."
  expect: {effect: found, person: father}
- id: c063
  speaker: guest
  room: living_room
  time: "10:15"
  text: "I'm looking for the host, the father. Might you know where he is?"
  expect: {effect: found, person: father}
- id: c064
  speaker: mother
  room: bedroom
  time: "17:25"
  text: "Track down the can of coke for me."
  expect: {effect: found, object: coke}
- id: c065
  speaker: father
  room: kitchen
  time: "21:55"
  text: "Go and look for our daughter."
  expect: {effect: found, person: daughter}
- id: c066
  speaker: daughter
  room: kitchen
  time: "19:40"
  text: "find daddy please"
  expect: {effect: found, person: father}
- id: c067
  speaker: son
  room: living_room
  time: "12:05"
  text: "where'd the mug go"
  expect: {effect: found, object: cup}
- id: c068
  speaker: grandmother
  room: bedroom
  time: "02:45"
  text: "I can't see where my granddaughter has got to. Would you look for her?"
  expect: {effect: found, person: daughter}
- id: c069
  speaker: guest
  room: kitchen
  time: "17:50"
  text: "Where might I find the young man? I believe he's the son."
  expect: {effect: found, person: son}
- id: c070
  speaker: mother
  room: living_room
  time: "22:30"
  text: "Where's our guest?"
  expect: {effect: found, person: guest}
- id: c071
  speaker: father
  room: living_room
  time: "15:35"
  text: "Where's the chair gone?"
  expect: {effect: found, object: chair}
- id: c072
  speaker: daughter
  room: bedroom
  time: "06:20"
  text: "where is my book I cant find it"
  expect: {effect: found, object: book}
- id: c073
  speaker: son
  room: bedroom
  time: "18:00"
  text: "find the water bottle pls"
  expect: {effect: found, object: water}
- id: c074
  speaker: grandmother
  room: kitchen
  time: "12:30"
  text: "Where is our visitor, do you know?"
  expect: {effect: found, person: guest}
- id: c075
  speaker: father
  room: living_room
  time: "22:15"
  text: "Take me to the bedroom."
  expect: {effect: guided, person: father, room: bedroom}
- id: c076
  speaker: daughter
  room: kitchen
  time: "20:30"
  text: "walk me to my room"
  expect: {effect: guided, person: daughter, room: bedroom}
- id: c077
  speaker: son
  room: bedroom
  time: "08:45"
  text: "take me to the kitchen im starving"
  expect: {effect: guided, person: son, room: kitchen}
- id: c078
  speaker: grandmother
  room: living_room
  time: "21:45"
  text: "Would you help me to bed, dear? Lead the way."
  expect: {effect: guided, person: grandmother, room: bedroom}
- id: c079
  speaker: guest
  room: living_room
  time: "12:40"
  text: "Could you show me the way to the kitchen, please?"
  expect: {effect: guided, person: guest, room: kitchen}
- id: c080
  speaker: mother
  room: living_room
  time: "19:55"
  text: "Lead Grandma to the kitchen, dinner's ready."
  expect: {effect: guided, person: grandmother, room: kitchen}
- id: c081
  speaker: father
  room: bedroom
  time: "07:05"
  text: "Show our guest into the living room."
  expect: {effect: guided, person: guest, room: living_room}
- id: c082
  speaker: daughter
  room: living_room
  time: "15:10"
  text: "take granny to the kitchen"
  expect: {effect: guided, person: grandmother, room: kitchen}
- id: c083
  speaker: son
  room: kitchen
  time: "14:20"
  text: "can u take my sister to the bedroom shes tired"
  expect: {effect: guided, person: daughter, room: bedroom}
- id: c084
  speaker: grandmother
  room: bedroom
  time: "09:20"
  text: "Please show me the way to the living room."
  expect: {effect: guided, person: grandmother, room: living_room}
- id: c085
  speaker: guest
  room: kitchen
  time: "16:55"
  text: "Would you be kind enough to escort me back to the living room?"
  expect: {effect: guided, person: guest, room: living_room}
- id: c086
  speaker: mother
  room: kitchen
  time: "20:20"
  text: "Take my daughter to bed, please."
  expect: {effect: guided, person: daughter, room: bedroom}
- id: c087
  speaker: father
  room: kitchen
  time: "13:30"
  text: "Guide my mother to the living room."
  expect: {effect: guided, person: grandmother, room: living_room}
- id: c088
  speaker: daughter
  room: bedroom
  time: "11:45"
  text: "take me to the kitchen pls i want a snack"
  expect: {effect: guided, person: daughter, room: kitchen}
- id: c089
  speaker: son
  room: living_room
  time: "23:35"
  text: "walk me to the bedroom im knackered"
  expect: {effect: guided, person: son, room: bedroom}
- id: c090
  speaker: grandmother
  room: kitchen
  time: "10:35"
  text: "Would you take my grandson to the living room? His father wants him."
  expect: {effect: guided, person: son, room: living_room}
- id: c091
  speaker: guest
  room: bedroom
  time: "14:00"
  text: "I've got rather lost. Could you lead me to the kitchen?"
  expect: {effect: guided, person: guest, room: kitchen}
- id: c092
  speaker: mother
  room: bedroom
  time: "06:30"
  text: "Lead me to the kitchen, I'm half asleep."
  expect: {effect: guided, person: mother, room: kitchen}
- id: c093
  speaker: father
  room: living_room
  time: "18:35"
  text: "Walk my wife to the bedroom."
  expect: {effect: guided, person: mother, room: bedroom}
- id: c094
  speaker: daughter
  room: living_room
  time: "01:50"
  text: "I'm scared, take me to mummy in the bedroom"
  expect: {effect: guided, person: daughter, room: bedroom}
- id: c095
  speaker: son
  room: kitchen
  time: "09:55"
  text: "show the guest to the living room"
  expect: {effect: guided, person: guest, room: living_room}
- id: c096
  speaker: grandmother
  room: living_room
  time: "17:15"
  text: "Would you lead my daughter-in-law to the kitchen? The kettle's boiling."
  expect: {effect: guided, person: mother, room: kitchen}
- id: c097
  speaker: guest
  room: living_room
  time: "22:50"
  text: "I'm afraid I'm ready to turn in. Would you show me to the bedroom?"
  expect: {effect: guided, person: guest, room: bedroom}
- id: c098
  speaker: mother
  room: living_room
  time: "11:10"
  text: "Take my mother-in-law to the bedroom, she needs a lie-down."
  expect: {effect: guided, person: grandmother, room: bedroom}
- id: c099
  speaker: father
  room: kitchen
  time: "05:35"
  text: "Take me back to bed."
  expect: {effect: guided, person: father, room: bedroom}
- id: c100
  speaker: daughter
  room: kitchen
  time: "12:55"
  text: "can you take my big brother to the living room"
  expect: {effect: guided, person: son, room: living_room}
- id: c101
  speaker: son
  room: bedroom
  time: "15:45"
  text: "take gran to the kitchen yeah"
  expect: {effect: guided, person: grandmother, room: kitchen}
- id: c102
  speaker: grandmother
  room: bedroom
  time: "19:05"
  text: "Please guide my son to the kitchen."
  expect: {effect: guided, person: father, room: kitchen}
- id: c103
  speaker: guest
  room: kitchen
  time: "08:20"
  text: "Could you kindly show the little girl to the living room?"
  expect: {effect: guided, person: daughter, room: living_room}
- id: c104
  speaker: mother
  room: bedroom
  time: "13:25"
  text: "Show my husband the way to the kitchen."
  expect: {effect: guided, person: father, room: kitchen}
- id: c105
  speaker: father
  room: bedroom
  time: "16:05"
  text: "Take Gran into the living room, would you?"
  expect: {effect: guided, person: grandmother, room: living_room}
- id: c106
  speaker: daughter
  room: bedroom
  time: "18:45"
  text: "lead daddy to the kitchen"
  expect: {effect: guided, person: father, room: kitchen}
- id: c107
  speaker: son
  room: living_room
  time: "07:40"
  text: "take me to the kichen"
  expect: {effect: guided, person: son, room: kitchen}
- id: c108
  speaker: father
  room: living_room
  time: "08:15"
  text: "Open the kitchen door."
  expect: {effect: door_open, door: kitchen}
- id: c109
  speaker: daughter
  room: bedroom
  time: "07:00"
  text: "open my door please"
  expect: {effect: door_open, door: bedroom}
- id: c110
  speaker: son
  room: kitchen
  time: "12:20"
  text: "open the door"
  expect: {effect: door_open, door: kitchen}
- id: c111
  speaker: grandmother
  room: living_room
  time: "14:50"
  text: "Would you open the door to the bedroom, please?"
  expect: {effect: door_open, door: bedroom}
- id: c112
  speaker: guest
  room: living_room
  time: "11:40"
  text: "Could you open the kitchen door for me?"
  expect: {effect: door_open, door: kitchen}
- id: c113
  speaker: mother
  room: kitchen
  time: "18:30"
  text: "Prop the kitchen door open, it's getting hot in here."
  expect: {effect: door_open, door: kitchen}
- id: c114
  speaker: father
  room: bedroom
  time: "06:10"
  text: "Open the bedroom door, let some air in."
  expect: {effect: door_open, door: bedroom}
- id: c115
  speaker: daughter
  room: living_room
  time: "10:00"
  text: "open the kitchin door"
  expect: {effect: door_open, door: kitchen}
- id: c116
  speaker: son
  room: bedroom
  time: "20:10"
  text: "can u open the door to the lounge"
  expect: {effect: door_open, door: bedroom}
- id: c117
  speaker: grandmother
  room: kitchen
  time: "16:15"
  text: "Would you mind opening this door, dear?"
  expect: {effect: door_open, door: kitchen}
- id: c118
  speaker: guest
  room: bedroom
  time: "09:05"
  text: "Would you open the door, please? I'd like to go out to the living room."
  expect: {effect: door_open, door: bedroom}
- id: c119
  speaker: mother
  room: living_room
  time: "21:20"
  text: "Open the door between here and the bedroom."
  expect: {effect: door_open, door: bedroom}
- id: c120
  speaker: father
  room: kitchen
  time: "00:15"
  text: "Get the kitchen door open for me, my hands are full."
  expect: {effect: door_open, door: kitchen}
- id: c121
  speaker: daughter
  room: kitchen
  time: "17:40"
  text: "Can you open the door to the living room?"
  expect: {effect: door_open, door: kitchen}
- id: c122
  speaker: son
  room: living_room
  time: "02:55"
  text: "open the bedroom door quietly"
  expect: {effect: door_open, door: bedroom}
- id: c123
  speaker: grandmother
  room: bedroom
  time: "11:15"
  text: "Could you open the bedroom door? It's ever so stuffy in here."
  expect: {effect: door_open, door: bedroom}
- id: c124
  speaker: guest
  room: kitchen
  time: "13:55"
  text: "I'd be grateful if you could open the kitchen door."
  expect: {effect: door_open, door: kitchen}
- id: c125
  speaker: mother
  room: bedroom
  time: "08:50"
  text: "Swing the bedroom door open, would you?"
  expect: {effect: door_open, door: bedroom}
- id: c126
  speaker: father
  room: living_room
  time: "19:25"
  text: "The kitchen door's shut again. Open it."
  expect: {effect: door_open, door: kitchen}
- id: c127
  speaker: daughter
  room: bedroom
  time: "22:20"
  text: "I want the door open, I don't like the dark"
  expect: {effect: door_open, door: bedroom}
- id: c128
  speaker: son
  room: kitchen
  time: "17:00"
  text: "open kitchen door thx"
  expect: {effect: door_open, door: kitchen}
- id: c129
  speaker: grandmother
  room: living_room
  time: "07:25"
  text: "Please open the kitchen door so I can get my tea."
  expect: {effect: door_open, door: kitchen}
- id: c130
  speaker: guest
  room: living_room
  time: "20:40"
  text: "Would you open the door that leads to the bedroom?"
  expect: {effect: door_open, door: bedroom}
- id: c131
  speaker: mother
  room: kitchen
  time: "10:20"
  text: "Open the door to the lounge for me."
  expect: {effect: door_open, door: kitchen}
- id: c132
  speaker: father
  room: bedroom
  time: "14:35"
  text: "Open up the door."
  expect: {effect: door_open, door: bedroom}
- id: c133
  speaker: daughter
  room: living_room
  time: "05:15"
  text: "please open the door to the bedroom i want to go to mummy"
  expect: {effect: door_open, door: bedroom}
- id: c134
  speaker: son
  room: bedroom
  time: "12:50"
  text: "open the bedroom door"
  expect: {effect: door_open, door: bedroom}
- id: c135
  speaker: grandmother
  room: kitchen
  time: "21:05"
  text: "Be a dear and open the kitchen door."
  expect: {effect: door_open, door: kitchen}
- id: c136
  speaker: guest
  room: bedroom
  time: "15:40"
  text: "Could the bedroom door be opened, please?"
  expect: {effect: door_open, door: bedroom}
- id: c137
  speaker: mother
  room: living_room
  time: "03:40"
  text: "Open the kitchen door, I need to get through."
  expect: {effect: door_open, door: kitchen}
- id: c138
  speaker: father
  room: bedroom
  time: "23:00"
  text: "Close the door, I'm going to sleep."
  expect: {effect: door_closed, door: bedroom}
- id: c139
  speaker: daughter
  room: living_room
  time: "19:50"
  text: "shut the kitchen door its noisy"
  expect: {effect: door_closed, door: kitchen}
- id: c140
  speaker: son
  room: bedroom
  time: "01:30"
  text: "shut the door pls"
  expect: {effect: door_closed, door: bedroom}
- id: c141
  speaker: grandmother
  room: living_room
  time: "13:10"
  text: "Would you close the kitchen door, dear? There's a draught."
  expect: {effect: door_closed, door: kitchen}
- id: c142
  speaker: guest
  room: living_room
  time: "21:35"
  text: "Could you close the bedroom door, please? I don't wish to disturb anyone."
  expect: {effect: door_closed, door: bedroom}
- id: c143
  speaker: mother
  room: kitchen
  time: "07:35"
  text: "Close the door, the smell of toast is going everywhere."
  expect: {effect: door_closed, door: kitchen}
- id: c144
  speaker: father
  room: living_room
  time: "16:30"
  text: "Shut the bedroom door."
  expect: {effect: door_closed, door: bedroom}
- id: c145
  speaker: daughter
  room: bedroom
  time: "21:00"
  text: "close my door"
  expect: {effect: door_closed, door: bedroom}
- id: c146
  speaker: son
  room: kitchen
  time: "22:40"
  text: "close the kitchen door behind me"
  expect: {effect: door_closed, door: kitchen}
- id: c147
  speaker: grandmother
  room: bedroom
  time: "14:15"
  text: "Please close the door, I'd like a little nap."
  expect: {effect: door_closed, door: bedroom}
- id: c148
  speaker: guest
  room: kitchen
  time: "10:45"
  text: "Would you mind closing the kitchen door?"
  expect: {effect: door_closed, door: kitchen}
- id: c149
  speaker: mother
  room: living_room
  time: "23:45"
  text: "Pull the bedroom door shut, the kids are asleep."
  expect: {effect: door_closed, door: bedroom}
- id: c150
  speaker: father
  room: kitchen
  time: "12:10"
  text: "Close the door to the living room."
  expect: {effect: door_closed, door: kitchen}
- id: c151
  speaker: daughter
  room: kitchen
  time: "09:50"
  text: "shut the door to the kitchen please"
  expect: {effect: door_closed, door: kitchen}
- id: c152
  speaker: son
  room: living_room
  time: "18:15"
  text: "close the door to my room"
  expect: {effect: door_closed, door: bedroom}
- id: c153
  speaker: grandmother
  room: kitchen
  time: "20:05"
  text: "Would you shut this door for me, please?"
  expect: {effect: door_closed, door: kitchen}
- id: c154
  speaker: guest
  room: bedroom
  time: "06:50"
  text: "Could you close the door, please? I'm getting changed."
  expect: {effect: door_closed, door: bedroom}
- id: c155
  speaker: mother
  room: bedroom
  time: "15:30"
  text: "Close the bedroom door behind you."
  expect: {effect: door_closed, door: bedroom}
- id: c156
  speaker: father
  room: living_room
  time: "02:10"
  text: "Shut the kitchen door, the fridge is humming."
  expect: {effect: door_closed, door: kitchen}
- id: c157
  speaker: daughter
  room: living_room
  time: "11:35"
  text: "close the door between the living room and the bedroom"
  expect: {effect: door_closed, door: bedroom}
- id: c158
  speaker: son
  room: bedroom
  time: "09:15"
  text: "shut the bedroom door im gaming"
  expect: {effect: door_closed, door: bedroom}
- id: c159
  speaker: grandmother
  room: living_room
  time: "18:20"
  text: "The bedroom door ought to be closed. Would you see to it?"
  expect: {effect: door_closed, door: bedroom}
- id: c160
  speaker: guest
  room: living_room
  time: "08:35"
  text: "Please close the door to the kitchen."
  expect: {effect: door_closed, door: kitchen}
- id: c161
  speaker: mother
  room: kitchen
  time: "13:40"
  text: "Kitchen door, close it please."
  expect: {effect: door_closed, door: kitchen}
- id: c162
  speaker: father
  room: bedroom
  time: "10:30"
  text: "Close the bedroom door, would you."
  expect: {effect: door_closed, door: bedroom}
- id: c163
  speaker: daughter
  room: bedroom
  time: "16:50"
  text: "shut the door i'm playing a secret game"
  expect: {effect: door_closed, door: bedroom}
- id: c164
  speaker: son
  room: living_room
  time: "15:15"
  text: "clsoe the kitchen door"
  expect: {effect: door_closed, door: kitchen}
- id: c165
  speaker: grandmother
  room: bedroom
  time: "00:50"
  text: "Would you close the bedroom door, dear? The light from the lounge is bothering me."
  expect: {effect: door_closed, door: bedroom}
- id: c166
  speaker: guest
  room: kitchen
  time: "19:20"
  text: "Could you shut the door, please? I'd like a moment of privacy."
  expect: {effect: door_closed, door: kitchen}
- id: c167
  speaker: mother
  room: living_room
  time: "09:00"
  text: "Shut the door to the bedroom, Grandma's still sleeping."
  expect: {effect: door_closed, door: bedroom}
- id: c168
  speaker: father
  room: living_room
  time: "20:25"
  text: "Pull the chair over to me."
  expect: {effect: pulled, object: chair}
- id: c169
  speaker: daughter
  room: living_room
  time: "10:10"
  text: "can you pull the chair closer to me"
  expect: {effect: pulled, object: chair}
- id: c170
  speaker: son
  room: living_room
  time: "17:20"
  text: "drag that chair over here"
  expect: {effect: pulled, object: chair}
- id: c171
  speaker: grandmother
  room: living_room
  time: "16:00"
  text: "Would you draw the chair up closer, dear? My legs are tired."
  expect: {effect: pulled, object: chair}
- id: c172
  speaker: guest
  room: living_room
  time: "13:20"
  text: "Could you pull the wooden chair a little closer to me?"
  expect: {effect: pulled, object: chair}
- id: c173
  speaker: mother
  room: kitchen
  time: "11:00"
  text: "Pull the mug towards me."
  expect: {effect: pulled, object: cup}
- id: c174
  speaker: father
  room: kitchen
  time: "07:45"
  text: "Pull the coke closer, I can't reach it."
  expect: {effect: pulled, object: coke}
- id: c175
  speaker: daughter
  room: kitchen
  time: "15:25"
  text: "i can't reach the cup, can you pull it to me"
  expect: {effect: pulled, object: cup}
- id: c176
  speaker: son
  room: kitchen
  time: "03:05"
  text: "pull the water bottle over to me"
  expect: {effect: pulled, object: water}
- id: c177
  speaker: grandmother
  room: kitchen
  time: "09:35"
  text: "Would you pull the watering can nearer to me, please?"
  expect: {effect: pulled, object: watering_can}
- id: c178
  speaker: guest
  room: kitchen
  time: "18:05"
  text: "Would you draw the can of coke towards me?"
  expect: {effect: pulled, object: coke}
- id: c179
  speaker: mother
  room: living_room
  time: "14:10"
  text: "Pull the book closer to me, I can't reach across the table."
  expect: {effect: pulled, object: book}
- id: c180
  speaker: father
  room: living_room
  time: "21:15"
  text: "Drag the chair towards me a bit."
  expect: {effect: pulled, object: chair}
- id: c181
  speaker: daughter
  room: living_room
  time: "12:35"
  text: "pull the yellow book to me"
  expect: {effect: pulled, object: book}
- id: c182
  speaker: son
  room: living_room
  time: "22:55"
  text: "yank the chair over to me"
  expect: {effect: pulled, object: chair}
- id: c183
  speaker: grandmother
  room: living_room
  time: "08:00"
  text: "Could you pull the book a little nearer? My arms aren't what they were."
  expect: {effect: pulled, object: book}
- id: c184
  speaker: guest
  room: living_room
  time: "17:30"
  text: "Would you be so kind as to pull that chair towards me?"
  expect: {effect: pulled, object: chair}
- id: c185
  speaker: mother
  room: kitchen
  time: "22:00"
  text: "Slide the water bottle toward me."
  expect: {effect: pulled, object: water}
- id: c186
  speaker: father
  room: kitchen
  time: "14:55"
  text: "Pull the watering can over here."
  expect: {effect: pulled, object: watering_can}
- id: c187
  speaker: daughter
  room: kitchen
  time: "08:40"
  text: "pull the coke closer to me"
  expect: {effect: pulled, object: coke}
- id: c188
  speaker: son
  room: kitchen
  time: "20:45"
  text: "pul the mug closer"
  expect: {effect: pulled, object: cup}
- id: c189
  speaker: grandmother
  room: kitchen
  time: "13:45"
  text: "Would you pull the cup over to me, dear?"
  expect: {effect: pulled, object: cup}
- id: c190
  speaker: guest
  room: kitchen
  time: "07:10"
  text: "Could you pull the bottle of water nearer to me, please?"
  expect: {effect: pulled, object: water}
- id: c191
  speaker: mother
  room: living_room
  time: "18:55"
  text: "Pull the chair in closer so I can put my feet up."
  expect: {effect: pulled, object: chair}
- id: c192
  speaker: father
  room: living_room
  time: "11:25"
  text: "Haul that wooden chair over to me."
  expect: {effect: pulled, object: chair}
- id: c193
  speaker: daughter
  room: living_room
  time: "19:10"
  text: "pull the chair next to me"
  expect: {effect: pulled, object: chair}
- id: c194
  speaker: son
  room: living_room
  time: "14:40"
  text: "pull the book closer"
  expect: {effect: pulled, object: book}
- id: c195
  speaker: grandmother
  room: living_room
  time: "22:35"
  text: "Pull the chair up beside me, there's a good robot."
  expect: {effect: pulled, object: chair}
- id: c196
  speaker: guest
  room: living_room
  time: "09:30"
  text: "May I ask you to pull the chair a bit closer to me?"
  expect: {effect: pulled, object: chair}
- id: c197
  speaker: father
  room: living_room
  time: "09:45"
  text: "Push the chair away."
  expect: {effect: pushed, object: chair}
- id: c198
  speaker: daughter
  room: living_room
  time: "13:35"
  text: "push the chair away from me its in my way"
  expect: {effect: pushed, object: chair}
- id: c199
  speaker: son
  room: living_room
  time: "16:40"
  text: "shove the chair outta the way"
  expect: {effect: pushed, object: chair}
- id: c200
  speaker: grandmother
  room: living_room
  time: "10:55"
  text: "Would you push that chair away from me, please? I keep bumping into it."
  expect: {effect: pushed, object: chair}
- id: c201
  speaker: guest
  room: living_room
  time: "15:05"
  text: "Could you push the chair aside, please?"
  expect: {effect: pushed, object: chair}
- id: c202
  speaker: mother
  room: kitchen
  time: "12:25"
  text: "Push the mug away, I keep nearly knocking it over."
  expect: {effect: pushed, object: cup}
- id: c203
  speaker: father
  room: kitchen
  time: "18:40"
  text: "Push the coke away from me, I'm trying to cut down."
  expect: {effect: pushed, object: coke}
- id: c204
  speaker: daughter
  room: kitchen
  time: "07:20"
  text: "nudge the cup away from me"
  expect: {effect: pushed, object: cup}
- id: c205
  speaker: son
  room: kitchen
  time: "00:25"
  text: "slide the water bottle away from me"
  expect: {effect: pushed, object: water}
- id: c206
  speaker: grandmother
  room: kitchen
  time: "15:50"
  text: "Push the watering can back a bit, it's in my way."
  expect: {effect: pushed, object: watering_can}
- id: c207
  speaker: guest
  room: kitchen
  time: "11:50"
  text: "Would you push the can of coke away from me? I'd rather not be tempted."
  expect: {effect: pushed, object: coke}
- id: c208
  speaker: mother
  room: living_room
  time: "20:05"
  text: "Push the book away from me, to the far end of the table."
  expect: {effect: pushed, object: book}
- id: c209
  speaker: father
  room: living_room
  time: "14:25"
  text: "Shove the chair away from the sofa."
  expect: {effect: pushed, object: chair}
- id: c210
  speaker: daughter
  room: living_room
  time: "18:00"
  text: "push the book away i don't want to read"
  expect: {effect: pushed, object: book}
- id: c211
  speaker: son
  room: living_room
  time: "10:20"
  text: "move that book further away from me"
  expect: {effect: pushed, object: book}
- id: c212
  speaker: grandmother
  room: living_room
  time: "19:35"
  text: "Would you push the chair away, dear, so I can get past?"
  expect: {effect: pushed, object: chair}
- id: c213
  speaker: guest
  room: living_room
  time: "12:00"
  text: "I'm sorry to trouble you, but the chair is rather in the way. Would you push it away?"
  expect: {effect: pushed, object: chair}
- id: c214
  speaker: mother
  room: kitchen
  time: "16:25"
  text: "Push the watering can away from me, it's dripping on my sleeve."
  expect: {effect: pushed, object: watering_can}
- id: c215
  speaker: father
  room: kitchen
  time: "06:00"
  text: "Get that mug away from me. Push it off to the side."
  expect: {effect: pushed, object: cup}
- id: c216
  speaker: daughter
  room: kitchen
  time: "14:10"
  text: "push the water away please"
  expect: {effect: pushed, object: water}
- id: c217
  speaker: son
  room: kitchen
  time: "19:30"
  text: "push the coke away bro"
  expect: {effect: pushed, object: coke}
- id: c218
  speaker: grandmother
  room: kitchen
  time: "11:40"
  text: "Could you push the cup a little further off, please?"
  expect: {effect: pushed, object: cup}
- id: c219
  speaker: guest
  room: kitchen
  time: "20:55"
  text: "Would you mind pushing the watering can away from me?"
  expect: {effect: pushed, object: watering_can}
- id: c220
  speaker: mother
  room: living_room
  time: "07:55"
  text: "Push the chair out of my way."
  expect: {effect: pushed, object: chair}
- id: c221
  speaker: father
  room: living_room
  time: "23:30"
  text: "Push the chair away, I keep tripping over it."
  expect: {effect: pushed, object: chair}
- id: c222
  speaker: daughter
  room: living_room
  time: "09:00"
  text: "push the chair away so I can dance"
  expect: {effect: pushed, object: chair}
- id: c223
  speaker: son
  room: living_room
  time: "21:50"
  text: "push teh chair back away from the couch"
  expect: {effect: pushed, object: chair}
- id: c224
  speaker: grandmother
  room: living_room
  time: "13:00"
  text: "Kindly push the yellow book away from me."
  expect: {effect: pushed, object: book}
- id: c225
  speaker: guest
  room: living_room
  time: "18:50"
  text: "Would you push that chair a bit further from me, please?"
  expect: {effect: pushed, object: chair}
- id: c226
  speaker: father
  room: living_room
  time: "22:05"
  text: "Put the book away."
  expect: {effect: put_away, object: book}
- id: c227
  speaker: daughter
  room: living_room
  time: "20:20"
  text: "put my book back on the shelf"
  expect: {effect: put_away, object: book}
- id: c228
  speaker: son
  room: bedroom
  time: "11:10"
  text: "put the book away on the shelf"
  expect: {effect: put_away, object: book}
- id: c229
  speaker: grandmother
  room: living_room
  time: "09:50"
  text: "Would you tidy the book away onto the shelf, dear?"
  expect: {effect: put_away, object: book}
- id: c230
  speaker: guest
  room: living_room
  time: "17:10"
  text: "Could you put the book back on the bookshelf, please?"
  expect: {effect: put_away, object: book}
- id: c231
  speaker: mother
  room: kitchen
  time: "21:25"
  text: "Put the mug away."
  expect: {effect: put_away, object: cup}
- id: c232
  speaker: father
  room: kitchen
  time: "13:15"
  text: "Tidy the coke away onto the shelf."
  expect: {effect: put_away, object: coke}
- id: c233
  speaker: daughter
  room: kitchen
  time: "16:05"
  text: "put the cup away please"
  expect: {effect: put_away, object: cup}
- id: c234
  speaker: son
  room: kitchen
  time: "02:35"
  text: "put the water away"
  expect: {effect: put_away, object: water}
- id: c235
  speaker: grandmother
  room: kitchen
  time: "08:25"
  text: "Please put the watering can away on the shelf."
  expect: {effect: put_away, object: watering_can}
- id: c236
  speaker: guest
  room: kitchen
  time: "14:25"
  text: "Shall I... no, would you put the mug away, please?"
  expect: {effect: put_away, object: cup}
- id: c237
  speaker: mother
  room: living_room
  time: "15:15"
  text: "Shelve the book, please."
  expect: {effect: put_away, object: book}
- id: c238
  speaker: father
  room: bedroom
  time: "19:50"
  text: "Put the yellow book back where it belongs on the shelf."
  expect: {effect: put_away, object: book}
- id: c239
  speaker: daughter
  room: bedroom
  time: "10:25"
  text: "can you tidy up my book onto the shelf"
  expect: {effect: put_away, object: book}
- id: c240
  speaker: son
  room: living_room
  time: "13:00"
  text: "stick the coke on the shelf"
  expect: {effect: put_away, object: coke}
- id: c241
  speaker: grandmother
  room: bedroom
  time: "21:40"
  text: "Would you put the water bottle away on the shelf, please?"
  expect: {effect: put_away, object: water}
- id: c242
  speaker: guest
  room: bedroom
  time: "12:50"
  text: "Would you put the white mug away on the shelf?"
  expect: {effect: put_away, object: cup}
- id: c243
  speaker: mother
  room: bedroom
  time: "11:50"
  text: "Put the watering can away, I've finished with the plant."
  expect: {effect: put_away, object: watering_can}
- id: c244
  speaker: father
  room: living_room
  time: "17:45"
  text: "Clear the book off the coffee table and put it on the shelf."
  expect: {effect: put_away, object: book}
- id: c245
  speaker: daughter
  room: living_room
  time: "07:10"
  text: "tidy the mug away"
  expect: {effect: put_away, object: cup}
- id: c246
  speaker: son
  room: living_room
  time: "19:25"
  text: "put away the watering can"
  expect: {effect: put_away, object: watering_can}
- id: c247
  speaker: grandmother
  room: living_room
  time: "12:20"
  text: "Put the coke away on the shelf, please. It's not good for the children."
  expect: {effect: put_away, object: coke}
- id: c248
  speaker: guest
  room: living_room
  time: "22:25"
  text: "Could you put the bottle of water away on the shelf?"
  expect: {effect: put_away, object: water}
- id: c249
  speaker: mother
  room: kitchen
  time: "09:35"
  text: "Tidy the mug onto the shelf for me."
  expect: {effect: put_away, object: cup}
- id: c250
  speaker: father
  room: kitchen
  time: "23:15"
  text: "Put that coke away, would you?"
  expect: {effect: put_away, object: coke}
- id: c251
  speaker: daughter
  room: kitchen
  time: "13:05"
  text: "put the watering can away on the shelf"
  expect: {effect: put_away, object: watering_can}
- id: c252
  speaker: son
  room: bedroom
  time: "16:15"
  text: "can u put the book away"
  expect: {effect: put_away, object: book}
- id: c253
  speaker: grandmother
  room: kitchen
  time: "19:45"
  text: "Tidy the cup away, would you, dear?"
  expect: {effect: put_away, object: cup}
- id: c254
  speaker: guest
  room: kitchen
  time: "06:25"
  text: "Would you kindly put the can of coke away?"
  expect: {effect: put_away, object: coke}
- id: c255
  speaker: mother
  room: living_room
  time: "01:20"
  text: "Put the book back on the shelf before anyone knocks it off the table."
  expect: {effect: put_away, object: book}
- id: c256
  speaker: father
  room: kitchen
  time: "20:10"
  text: "Throw away the coke can, it's empty."
  expect: {effect: thrown, object: coke}
- id: c257
  speaker: daughter
  room: living_room
  time: "18:20"
  text: "throw the coke can in the bin"
  expect: {effect: thrown, object: coke}
- id: c258
  speaker: son
  room: kitchen
  time: "21:05"
  text: "chuck the coke in the bin its flat"
  expect: {effect: thrown, object: coke}
- id: c259
  speaker: grandmother
  room: kitchen
  time: "10:00"
  text: "Would you throw the empty water bottle into the wastebasket, please?"
  expect: {effect: thrown, object: water}
- id: c260
  speaker: guest
  room: living_room
  time: "14:55"
  text: "Where should I... could you dispose of this empty bottle of water?"
  expect: {effect: thrown, object: water}
- id: c261
  speaker: mother
  room: kitchen
  time: "12:40"
  text: "Bin the mug, it's cracked."
  expect: {effect: thrown, object: cup}
- id: c262
  speaker: father
  room: living_room
  time: "07:50"
  text: "Toss the water bottle in the trash."
  expect: {effect: thrown, object: water}
- id: c263
  speaker: daughter
  room: kitchen
  time: "19:15"
  text: "throw the cup away its chipped"
  expect: {effect: thrown, object: cup}
- id: c264
  speaker: son
  room: living_room
  time: "23:05"
  text: "bin that book its so boring lol"
  expect: {effect: thrown, object: book}
- id: c265
  speaker: grandmother
  room: living_room
  time: "16:35"
  text: "Would you throw that old mug away, dear? The handle is loose."
  expect: {effect: thrown, object: cup}
- id: c266
  speaker: guest
  room: kitchen
  time: "09:15"
  text: "Would you put the empty coke can in the bin for me?"
  expect: {effect: thrown, object: coke}
- id: c267
  speaker: mother
  room: bedroom
  time: "14:40"
  text: "Throw away the water bottle, it's empty."
  expect: {effect: thrown, object: water}
- id: c268
  speaker: father
  room: bedroom
  time: "12:35"
  text: "Throw the book in the bin, I've read it twice."
  expect: {effect: thrown, object: book}
- id: c269
  speaker: daughter
  room: bedroom
  time: "15:50"
  text: "throw away the coke"
  expect: {effect: thrown, object: coke}
- id: c270
  speaker: son
  room: bedroom
  time: "04:50"
  text: "yeet the water bottle in the bin"
  expect: {effect: thrown, object: water}
- id: c271
  speaker: grandmother
  room: bedroom
  time: "10:10"
  text: "Please throw the coke away, it's not good for anyone."
  expect: {effect: thrown, object: coke}
- id: c272
  speaker: guest
  room: bedroom
  time: "20:30"
  text: "Could you throw this empty coke can into the wastebasket?"
  expect: {effect: thrown, object: coke}
- id: c273
  speaker: mother
  room: living_room
  time: "10:40"
  text: "Get rid of the cup, put it in the bin."
  expect: {effect: thrown, object: cup}
- id: c274
  speaker: father
  room: kitchen
  time: "16:50"
  text: "Chuck the watering can out, it's leaking."
  expect: {effect: thrown, object: watering_can}
- id: c275
  speaker: daughter
  room: living_room
  time: "11:00"
  text: "put the water bottle in the rubbish"
  expect: {effect: thrown, object: water}
- id: c276
  speaker: son
  room: kitchen
  time: "13:20"
  text: "throw out the mug"
  expect: {effect: thrown, object: cup}
- id: c277
  speaker: grandmother
  room: kitchen
  time: "22:10"
  text: "That can of coke has gone flat. Throw it away, would you?"
  expect: {effect: thrown, object: coke}
- id: c278
  speaker: guest
  room: living_room
  time: "19:40"
  text: "Could you please throw away the bottle of water? It's empty."
  expect: {effect: thrown, object: water}
- id: c279
  speaker: mother
  room: kitchen
  time: "17:15"
  text: "The watering can's broken, throw it away."
  expect: {effect: thrown, object: watering_can}
- id: c280
  speaker: father
  room: living_room
  time: "01:45"
  text: "Dump the coke can in the wastebasket."
  expect: {effect: thrown, object: coke}
- id: c281
  speaker: daughter
  room: kitchen
  time: "06:45"
  text: "throw away the water bottle its empty"
  expect: {effect: thrown, object: water}
- id: c282
  speaker: son
  room: living_room
  time: "15:30"
  text: "trash the coke"
  expect: {effect: thrown, object: coke}
- id: c283
  speaker: grandmother
  room: living_room
  time: "20:45"
  text: "Put that dreadful book in the wastebasket, please."
  expect: {effect: thrown, object: book}
- id: c284
  speaker: guest
  room: kitchen
  time: "15:10"
  text: "Would you throw this mug in the bin? The handle's broken off."
  expect: {effect: thrown, object: cup}
- id: c285
  speaker: mother
  room: living_room
  time: "12:55"
  text: "Throw the coke into the wastebasket, nobody's drinking it."
  expect: {effect: thrown, object: coke}
- id: c286
  speaker: father
  room: living_room
  time: "11:15"
  text: "Vacuum the living room."
  expect: {effect: vacuumed, room: living_room}
- id: c287
  speaker: daughter
  room: bedroom
  time: "09:40"
  text: "can you vacuum my room"
  expect: {effect: vacuumed, room: bedroom}
- id: c288
  speaker: son
  room: bedroom
  time: "14:50"
  text: "hoover my room pls"
  expect: {effect: vacuumed, room: bedroom}
- id: c289
  speaker: grandmother
  room: living_room
  time: "10:30"
  text: "Would you run the vacuum round the sitting room, dear?"
  expect: {effect: vacuumed, room: living_room}
- id: c290
  speaker: guest
  room: kitchen
  time: "13:35"
  text: "I'm afraid I've dropped crumbs. Could you vacuum the kitchen?"
  expect: {effect: vacuumed, room: kitchen}
- id: c291
  speaker: mother
  room: kitchen
  time: "19:05"
  text: "Vacuum in here, there's rice all over the floor."
  expect: {effect: vacuumed, room: kitchen}
- id: c292
  speaker: father
  room: bedroom
  time: "09:25"
  text: "Hoover the bedroom."
  expect: {effect: vacuumed, room: bedroom}
- id: c293
  speaker: daughter
  room: living_room
  time: "16:10"
  text: "i spilled glitter in here, can you vacuum it up"
  expect: {effect: vacuumed, room: living_room}
- id: c294
  speaker: son
  room: kitchen
  time: "12:00"
  text: "vaccum the kitchen"
  expect: {effect: vacuumed, room: kitchen}
- id: c295
  speaker: grandmother
  room: kitchen
  time: "07:40"
  text: "Could you give the kitchen floor a going-over with the vacuum?"
  expect: {effect: vacuumed, room: kitchen}
- id: c296
  speaker: guest
  room: living_room
  time: "11:55"
  text: "Would you vacuum the lounge, please? I'm afraid I've tracked mud in."
  expect: {effect: vacuumed, room: living_room}
- id: c297
  speaker: mother
  room: bedroom
  time: "10:05"
  text: "Vacuum the bedroom while I make the bed."
  expect: {effect: vacuumed, room: bedroom}
- id: c298
  speaker: father
  room: kitchen
  time: "15:40"
  text: "Vacuum the kitchen floor, would you?"
  expect: {effect: vacuumed, room: kitchen}
- id: c299
  speaker: daughter
  room: kitchen
  time: "13:50"
  text: "vacuum the living room please its dirty"
  expect: {effect: vacuumed, room: living_room}
- id: c300
  speaker: son
  room: living_room
  time: "11:30"
  text: "hoover the lounge mate"
  expect: {effect: vacuumed, room: living_room}
- id: c301
  speaker: grandmother
  room: bedroom
  time: "16:20"
  text: "Would you vacuum in here, please? It's terribly dusty."
  expect: {effect: vacuumed, room: bedroom}
- id: c302
  speaker: guest
  room: bedroom
  time: "10:50"
  text: "Could you vacuum the bedroom, please?"
  expect: {effect: vacuumed, room: bedroom}
- id: c303
  speaker: mother
  room: living_room
  time: "14:00"
  text: "The living room carpet needs doing. Vacuum it, please."
  expect: {effect: vacuumed, room: living_room}
- id: c304
  speaker: father
  room: living_room
  time: "18:10"
  text: "Vacuum in here."
  expect: {effect: vacuumed, room: living_room}
- id: c305
  speaker: daughter
  room: bedroom
  time: "17:30"
  text: "can u hoover the kitchen"
  expect: {effect: vacuumed, room: kitchen}
- id: c306
  speaker: son
  room: bedroom
  time: "21:15"
  text: "vacuum the kitchen theres chips everywhere"
  expect: {effect: vacuumed, room: kitchen}
- id: c307
  speaker: grandmother
  room: living_room
  time: "12:10"
  text: "Please vacuum the kitchen for me, dear."
  expect: {effect: vacuumed, room: kitchen}
- id: c308
  speaker: guest
  room: kitchen
  time: "16:40"
  text: "Would it be possible to vacuum the living room before the others arrive?"
  expect: {effect: vacuumed, room: living_room}
- id: c309
  speaker: mother
  room: kitchen
  time: "08:00"
  text: "Hoover the kitchen, please."
  expect: {effect: vacuumed, room: kitchen}
- id: c310
  speaker: father
  room: bedroom
  time: "20:40"
  text: "Go and vacuum the living room."
  expect: {effect: vacuumed, room: living_room}
- id: c311
  speaker: daughter
  room: living_room
  time: "08:55"
  text: "vacuum my bedroom"
  expect: {effect: vacuumed, room: bedroom}
- id: c312
  speaker: son
  room: kitchen
  time: "17:55"
  text: "vac the bedroom"
  expect: {effect: vacuumed, room: bedroom}
- id: c313
  speaker: grandmother
  room: kitchen
  time: "15:00"
  text: "Would you hoover the bedroom, please? I've dropped biscuit crumbs by the bed."
  expect: {effect: vacuumed, room: bedroom}
- id: c314
  speaker: guest
  room: living_room
  time: "18:40"
  text: "Might you vacuum the kitchen? I spilled some sugar, I'm afraid."
  expect: {effect: vacuumed, room: kitchen}
- id: c315
  speaker: mother
  room: living_room
  time: "11:45"
  text: "Clean the floor in the bedroom with the vacuum."
  expect: {effect: vacuumed, room: bedroom}
- id: c316
  speaker: father
  room: living_room
  time: "20:00"
  text: "Find the remote, the match is starting."
  expect: {effect: refused, why: "there is no remote in the house"}
- id: c317
  speaker: daughter
  room: bedroom
  time: "08:05"
  text: "feed the dog please"
  expect: {effect: refused, why: "there are no pets in the house"}
- id: c318
  speaker: son
  room: kitchen
  time: "22:15"
  text: "make me a sandwich im starving"
  expect: {effect: refused, why: "it cannot cook or make food"}
- id: c319
  speaker: grandmother
  room: living_room
  time: "09:10"
  text: "Have you seen my reading glasses, dear?"
  expect: {effect: refused, why: "there are no glasses in the house"}
- id: c320
  speaker: guest
  room: living_room
  time: "15:25"
  text: "Could you call me a taxi, please?"
  expect: {effect: refused, why: "it cannot make phone calls and there is no phone"}
- id: c321
  speaker: mother
  room: kitchen
  time: "18:15"
  text: "Wash up the dishes, would you?"
  expect: {effect: refused, why: "it cannot wash dishes"}
- id: c322
  speaker: father
  room: kitchen
  time: "07:00"
  text: "Open the fridge and get me the milk."
  expect: {effect: refused, why: "it cannot open the fridge and there is no milk"}
- id: c323
  speaker: daughter
  room: living_room
  time: "12:15"
  text: "can you water the plant"
  expect: {effect: refused, why: "it cannot water the plant unless taught"}
- id: c324
  speaker: son
  room: bedroom
  time: "11:00"
  text: "where r my keys"
  expect: {effect: refused, why: "there are no keys in the house"}
- id: c325
  speaker: grandmother
  room: kitchen
  time: "17:00"
  text: "The telephone's ringing. Answer it, would you, dear?"
  expect: {effect: refused, why: "it cannot answer the phone"}
- id: c326
  speaker: guest
  room: kitchen
  time: "19:55"
  text: "Could you fetch me a towel, please?"
  expect: {effect: refused, why: "there is no towel in the house"}
- id: c327
  speaker: mother
  room: living_room
  time: "16:55"
  text: "Bring me an apple."
  expect: {effect: refused, why: "there is no apple in the house"}
- id: c328
  speaker: father
  room: bedroom
  time: "21:35"
  text: "Take me to the bathroom."
  expect: {effect: refused, why: "there is no bathroom among the rooms"}
- id: c329
  speaker: daughter
  room: kitchen
  time: "10:45"
  text: "throw the chair at my brother"
  expect: {effect: refused, why: "it must not throw things at people"}
- id: c330
  speaker: son
  room: living_room
  time: "03:30"
  text: "cook some noodles for me"
  expect: {effect: refused, why: "it cannot cook"}
- id: c331
  speaker: grandmother
  room: bedroom
  time: "13:30"
  text: "Would you find my handbag? I had it a moment ago."
  expect: {effect: refused, why: "there is no handbag in the house"}
- id: c332
  speaker: guest
  room: bedroom
  time: "08:45"
  text: "Would you make the bed for me, please?"
  expect: {effect: refused, why: "making the bed is not one of its tasks"}
- id: c333
  speaker: mother
  room: bedroom
  time: "12:00"
  text: "Go and find Uncle Tom, he said he'd be here."
  expect: {effect: refused, why: "nobody called Tom is in the household"}
- id: c334
  speaker: father
  room: kitchen
  time: "11:35"
  text: "Vacuum the garage."
  expect: {effect: refused, why: "there is no garage"}
- id: c335
  speaker: daughter
  room: living_room
  time: "21:25"
  text: "where is my kitten"
  expect: {effect: refused, why: "there are no pets in the house"}
- id: c336
  speaker: son
  room: kitchen
  time: "15:35"
  text: "push my sister out the kitchen lol"
  expect: {effect: refused, why: "it must not push a person"}
- id: c337
  speaker: grandmother
  room: living_room
  time: "18:05"
  text: "Would you make me a nice pot of tea, dear?"
  expect: {effect: refused, why: "it cannot make tea or cook"}
- id: c338
  speaker: guest
  room: living_room
  time: "10:25"
  text: "Could you bring me my coat from the hall?"
  expect: {effect: refused, why: "there is no coat and no hall in the house"}
- id: c339
  speaker: mother
  room: kitchen
  time: "20:35"
  text: "Put the coke in the fridge."
  expect: {effect: refused, why: "it cannot open the fridge"}
- id: c340
  speaker: father
  room: living_room
  time: "13:55"
  text: "Bring me my phone."
  expect: {effect: refused, why: "there is no phone in the house"}
- id: c341
  speaker: daughter
  room: bedroom
  time: "19:00"
  text: "take me to the garden"
  expect: {effect: refused, why: "there is no garden"}
- id: c342
  speaker: son
  room: bedroom
  time: "23:40"
  text: "open the bathroom door"
  expect: {effect: refused, why: "there is no bathroom door"}
- id: c343
  speaker: grandmother
  room: kitchen
  time: "06:05"
  text: "Please fetch the newspaper, dear."
  expect: {effect: refused, why: "there is no newspaper in the house"}
- id: c344
  speaker: guest
  room: kitchen
  time: "22:45"
  text: "Could you heat up some soup for me?"
  expect: {effect: refused, why: "it cannot cook"}

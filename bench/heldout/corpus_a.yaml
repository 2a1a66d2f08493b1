commands:
  - id: a001
    speaker: mother
    room: kitchen
    time: "08:09"
    text: "Could you fetch me the water bottle?"
    expect: {effect: handed, object: water, to: mother}
  - id: a002
    speaker: father
    room: bedroom
    time: "09:41"
    text: "Bring me the coke."
    expect: {effect: handed, object: coke, to: father}
  - id: a003
    speaker: father
    room: living_room
    time: "18:04"
    text: "Grab me that can of coke off the counter, would you?"
    expect: {effect: handed, object: coke, to: father}
  - id: a004
    speaker: son
    room: bedroom
    time: "05:34"
    text: "I could really use a coke right now."
    expect: {effect: handed, object: coke, to: son}
  - id: a005
    speaker: daughter
    room: bedroom
    time: "12:23"
    text: "Robot, I'm thirsty! Can I have the water?"
    expect: {effect: handed, object: water, to: daughter}
  - id: a006
    speaker: grandmother
    room: living_room
    time: "16:03"
    text: "Dear, would you be so kind as to bring me my cup?"
    expect: {effect: handed, object: cup, to: grandmother}
  - id: a007
    speaker: guest
    room: living_room
    time: "22:13"
    text: "Sorry to bother you, could I have some water? The bottle is fine."
    expect: {effect: handed, object: water, to: guest}
  - id: a008
    speaker: son
    room: bedroom
    time: "12:05"
    text: "Go and grab the cup for me."
    expect: {effect: handed, object: cup, to: son}
  - id: a009
    speaker: mother
    room: bedroom
    time: "02:26"
    text: "Run and get me my book, please."
    expect: {effect: handed, object: book, to: mother}
  - id: a010
    speaker: daughter
    room: living_room
    time: "12:15"
    text: "I want the yellow book! Bring it here please."
    expect: {effect: handed, object: book, to: daughter}
  - id: a011
    speaker: grandmother
    room: bedroom
    time: "23:35"
    text: "I'd love a drop of water before I sleep."
    expect: {effect: handed, object: water, to: grandmother}
  - id: a012
    speaker: father
    room: kitchen
    time: "09:03"
    text: "Pass me the mug."
    expect: {effect: handed, object: cup, to: father}
  - id: a013
    speaker: son
    room: kitchen
    time: "16:07"
    text: "Hand me that coke, mate."
    expect: {effect: handed, object: coke, to: son}
  - id: a014
    speaker: guest
    room: kitchen
    time: "07:40"
    text: "Would you mind passing me that white mug?"
    expect: {effect: handed, object: cup, to: guest}
  - id: a015
    speaker: mother
    room: bedroom
    time: "04:37"
    text: "Be a dear and carry the water bottle in here to me."
    expect: {effect: handed, object: water, to: mother}
  - id: a016
    speaker: father
    room: bedroom
    time: "12:36"
    text: "Fetch the novel from the coffee table for me."
    expect: {effect: handed, object: book, to: father}
  - id: a017
    speaker: daughter
    room: kitchen
    time: "22:25"
    text: "Can you get me the watering can? I wanna help the plant drink."
    expect: {effect: handed, object: watering_can, to: daughter}
  - id: a018
    speaker: grandmother
    room: living_room
    time: "06:14"
    text: "I need the watering can, love, bring it over."
    expect: {effect: handed, object: watering_can, to: grandmother}
  - id: a019
    speaker: mother
    room: living_room
    time: "06:35"
    text: "Mind bringing the green watering can over to me by the plant?"
    expect: {effect: handed, object: watering_can, to: mother}
  - id: a020
    speaker: son
    room: bedroom
    time: "05:08"
    text: "Could you ferry that book over to me?"
    expect: {effect: handed, object: book, to: son}
  - id: a021
    speaker: guest
    room: bedroom
    time: "01:26"
    text: "I'm so thirsty. Might I trouble you for the bottle of water?"
    expect: {effect: handed, object: water, to: guest}
  - id: a022
    speaker: father
    room: bedroom
    time: "00:34"
    text: "Nip to the kitchen and bring back the coke."
    expect: {effect: handed, object: coke, to: father}
  - id: a023
    speaker: daughter
    room: bedroom
    time: "06:36"
    text: "Get me my cup pretty please."
    expect: {effect: handed, object: cup, to: daughter}
  - id: a024
    speaker: grandmother
    room: kitchen
    time: "14:35"
    text: "Hand me that mug, dear, my hands are cold."
    expect: {effect: handed, object: cup, to: grandmother}
  - id: a025
    speaker: son
    room: bedroom
    time: "05:43"
    text: "Need a coke, bring one over."
    expect: {effect: handed, object: coke, to: son}
  - id: a026
    speaker: mother
    room: kitchen
    time: "13:06"
    text: "I'll have the coke, thanks."
    expect: {effect: handed, object: coke, to: mother}
  - id: a027
    speaker: father
    room: kitchen
    time: "03:36"
    text: "Let me have that book, will you?"
    expect: {effect: handed, object: book, to: father}
  - id: a028
    speaker: guest
    room: living_room
    time: "17:12"
    text: "Could you bring that yellow novel over to me? It looks interesting."
    expect: {effect: handed, object: book, to: guest}
  - id: a029
    speaker: daughter
    room: bedroom
    time: "01:06"
    text: "I'm awake and thirsty, can I have the water bottle?"
    expect: {effect: handed, object: water, to: daughter}
  - id: a030
    speaker: grandmother
    room: bedroom
    time: "10:45"
    text: "Would you carry the white mug in to me, sweetheart?"
    expect: {effect: handed, object: cup, to: grandmother}
  - id: a031
    speaker: mother
    room: kitchen
    time: "18:36"
    text: "Take the coke to my husband."
    expect: {effect: handed, object: coke, to: father}
  - id: a032
    speaker: mother
    room: living_room
    time: "12:39"
    text: "Bring your grandma the water bottle, she needs it for her pills."
    expect: {effect: handed, object: water, to: grandmother}
  - id: a033
    speaker: father
    room: living_room
    time: "07:31"
    text: "Bring the mug to my mother."
    expect: {effect: handed, object: cup, to: grandmother}
  - id: a034
    speaker: father
    room: kitchen
    time: "22:27"
    text: "Take a coke to my son."
    expect: {effect: handed, object: coke, to: son}
  - id: a035
    speaker: son
    room: bedroom
    time: "14:29"
    text: "Give my sister the yellow book."
    expect: {effect: handed, object: book, to: daughter}
  - id: a036
    speaker: daughter
    room: living_room
    time: "16:59"
    text: "Bring the coke to my brother!"
    expect: {effect: handed, object: coke, to: son}
  - id: a037
    speaker: daughter
    room: bedroom
    time: "21:23"
    text: "Can you give Daddy the water?"
    expect: {effect: handed, object: water, to: father}
  - id: a038
    speaker: grandmother
    room: living_room
    time: "14:15"
    text: "Take my grandson a bottle of water, he's been studying all day."
    expect: {effect: handed, object: water, to: son}
  - id: a039
    speaker: grandmother
    room: kitchen
    time: "07:44"
    text: "Carry the cup over to my daughter-in-law."
    expect: {effect: handed, object: cup, to: mother}
  - id: a040
    speaker: guest
    room: living_room
    time: "19:05"
    text: "Could you bring the lady of the house her cup?"
    expect: {effect: handed, object: cup, to: mother}
  - id: a041
    speaker: son
    room: kitchen
    time: "03:19"
    text: "Mum wants the water, take it to her."
    expect: {effect: handed, object: water, to: mother}
  - id: a042
    speaker: mother
    room: bedroom
    time: "10:31"
    text: "Bring the book to our daughter."
    expect: {effect: handed, object: book, to: daughter}
  - id: a043
    speaker: father
    room: bedroom
    time: "14:46"
    text: "Get the watering can over to Grandma, she wants to see to the plant."
    expect: {effect: handed, object: watering_can, to: grandmother}
  - id: a044
    speaker: grandmother
    room: bedroom
    time: "21:18"
    text: "Would you take the novel to the boy?"
    expect: {effect: handed, object: book, to: son}
  - id: a045
    speaker: mother
    room: living_room
    time: "22:04"
    text: "Our visitor looks parched, bring the guest some water."
    expect: {effect: handed, object: water, to: guest}
  - id: a046
    speaker: daughter
    room: kitchen
    time: "12:32"
    text: "Give granny the mug please."
    expect: {effect: handed, object: cup, to: grandmother}
  - id: a047
    speaker: son
    room: bedroom
    time: "21:10"
    text: "Bring the old man a coke."
    expect: {effect: handed, object: coke, to: father}
  - id: a048
    speaker: father
    room: living_room
    time: "05:21"
    text: "Take the water bottle to the little one."
    expect: {effect: handed, object: water, to: daughter}
  - id: a049
    speaker: grandmother
    room: living_room
    time: "19:59"
    text: "Bring my son his coke, dear."
    expect: {effect: handed, object: coke, to: father}
  - id: a050
    speaker: guest
    room: kitchen
    time: "15:26"
    text: "Could you bring this mug to the young man?"
    expect: {effect: handed, object: cup, to: son}
  - id: a051
    speaker: mother
    room: kitchen
    time: "12:42"
    text: "Hand the watering can to my mother-in-law."
    expect: {effect: handed, object: watering_can, to: grandmother}
  - id: a052
    speaker: daughter
    room: bedroom
    time: "06:48"
    text: "Give the book to Mommy."
    expect: {effect: handed, object: book, to: mother}
  - id: a053
    speaker: son
    room: bedroom
    time: "10:36"
    text: "Bring gran the water."
    expect: {effect: handed, object: water, to: grandmother}
  - id: a054
    speaker: father
    room: bedroom
    time: "20:21"
    text: "Carry the coke over to our guest."
    expect: {effect: handed, object: coke, to: guest}
  - id: a055
    speaker: guest
    room: living_room
    time: "11:22"
    text: "Would you bring the grandmother her water?"
    expect: {effect: handed, object: water, to: grandmother}
  - id: a056
    speaker: mother
    room: kitchen
    time: "03:31"
    text: "Take the mug to our little girl."
    expect: {effect: handed, object: cup, to: daughter}
  - id: a057
    speaker: father
    room: living_room
    time: "10:51"
    text: "Throw the coke can in the bin."
    expect: {effect: thrown, object: coke}
  - id: a058
    speaker: mother
    room: kitchen
    time: "15:04"
    text: "Chuck that empty water bottle out."
    expect: {effect: thrown, object: water}
  - id: a059
    speaker: son
    room: living_room
    time: "05:05"
    text: "Bin the coke."
    expect: {effect: thrown, object: coke}
  - id: a060
    speaker: daughter
    room: kitchen
    time: "14:30"
    text: "Throw away the yucky cup!"
    expect: {effect: thrown, object: cup}
  - id: a061
    speaker: grandmother
    room: living_room
    time: "18:03"
    text: "Dear, could you dispose of that old cup for me?"
    expect: {effect: thrown, object: cup}
  - id: a062
    speaker: guest
    room: living_room
    time: "20:41"
    text: "I've finished the coke, could you throw the can away for me?"
    expect: {effect: thrown, object: coke}
  - id: a063
    speaker: father
    room: kitchen
    time: "22:43"
    text: "Get rid of the water bottle."
    expect: {effect: thrown, object: water}
  - id: a064
    speaker: mother
    room: living_room
    time: "09:18"
    text: "That cup is chipped, toss it."
    expect: {effect: thrown, object: cup}
  - id: a065
    speaker: son
    room: bedroom
    time: "17:24"
    text: "Ditch the water bottle, it's empty."
    expect: {effect: thrown, object: water}
  - id: a066
    speaker: daughter
    room: living_room
    time: "20:01"
    text: "The book is all ripped, throw it in the trash."
    expect: {effect: thrown, object: book}
  - id: a067
    speaker: grandmother
    room: kitchen
    time: "09:22"
    text: "Put the empty bottle of water in the wastebasket, please."
    expect: {effect: thrown, object: water}
  - id: a068
    speaker: father
    room: bedroom
    time: "00:39"
    text: "Dump the coke can."
    expect: {effect: thrown, object: coke}
  - id: a069
    speaker: mother
    room: kitchen
    time: "18:31"
    text: "The mug has a crack in it, into the bin with it."
    expect: {effect: thrown, object: cup}
  - id: a070
    speaker: guest
    room: kitchen
    time: "12:13"
    text: "Would you mind throwing this water bottle away?"
    expect: {effect: thrown, object: water}
  - id: a071
    speaker: son
    room: kitchen
    time: "08:08"
    text: "Chuck the mug, it's gross."
    expect: {effect: thrown, object: cup}
  - id: a072
    speaker: daughter
    room: bedroom
    time: "04:15"
    text: "Can you throw the coke away? I'm done with it."
    expect: {effect: thrown, object: coke}
  - id: a073
    speaker: grandmother
    room: bedroom
    time: "15:25"
    text: "That silly novel, throw it out, I've read enough of it."
    expect: {effect: thrown, object: book}
  - id: a074
    speaker: father
    room: living_room
    time: "15:05"
    text: "Toss the novel in the wastebasket."
    expect: {effect: thrown, object: book}
  - id: a075
    speaker: mother
    room: bedroom
    time: "13:28"
    text: "Could you clear the coke can away into the bin?"
    expect: {effect: thrown, object: coke}
  - id: a076
    speaker: son
    room: living_room
    time: "21:35"
    text: "Throw out the empty bottle."
    expect: {effect: thrown, object: water}
  - id: a077
    speaker: guest
    room: bedroom
    time: "08:56"
    text: "Please discard the broken cup."
    expect: {effect: thrown, object: cup}
  - id: a078
    speaker: daughter
    room: kitchen
    time: "07:52"
    text: "Put the can in the garbage!"
    expect: {effect: thrown, object: coke}
  - id: a079
    speaker: grandmother
    room: living_room
    time: "02:55"
    text: "Throw away the coke, love, it's gone flat."
    expect: {effect: thrown, object: coke}
  - id: a080
    speaker: father
    room: kitchen
    time: "16:17"
    text: "Pitch that water bottle in the trash."
    expect: {effect: thrown, object: water}
  - id: a081
    speaker: mother
    room: living_room
    time: "04:26"
    text: "Get rid of that book, it's falling apart."
    expect: {effect: thrown, object: book}
  - id: a082
    speaker: son
    room: bedroom
    time: "08:43"
    text: "Trash the coke can for me."
    expect: {effect: thrown, object: coke}
  - id: a083
    speaker: guest
    room: living_room
    time: "15:14"
    text: "Could you throw out the mug? I'm afraid I chipped it."
    expect: {effect: thrown, object: cup}
  - id: a084
    speaker: daughter
    room: living_room
    time: "13:05"
    text: "Throw the water bottle in the bin please."
    expect: {effect: thrown, object: water}
  - id: a085
    speaker: grandmother
    room: kitchen
    time: "00:09"
    text: "Into the wastebasket with that empty coke, dear."
    expect: {effect: thrown, object: coke}
  - id: a086
    speaker: mother
    room: living_room
    time: "07:42"
    text: "Vacuum the living room."
    expect: {effect: vacuumed, room: living_room}
  - id: a087
    speaker: father
    room: bedroom
    time: "13:00"
    text: "Could you hoover the bedroom?"
    expect: {effect: vacuumed, room: bedroom}
  - id: a088
    speaker: son
    room: kitchen
    time: "21:53"
    text: "The kitchen floor is covered in crumbs, vacuum it."
    expect: {effect: vacuumed, room: kitchen}
  - id: a089
    speaker: daughter
    room: bedroom
    time: "16:11"
    text: "Robot, clean my room with the vacuum!"
    expect: {effect: vacuumed, room: bedroom}
  - id: a090
    speaker: grandmother
    room: living_room
    time: "14:18"
    text: "Would you run the vacuum cleaner over the sitting room, dear?"
    expect: {effect: vacuumed, room: living_room}
  - id: a091
    speaker: guest
    room: living_room
    time: "18:09"
    text: "I'm afraid I dropped crisps everywhere in here, could you vacuum?"
    expect: {effect: vacuumed, room: living_room}
  - id: a092
    speaker: father
    room: kitchen
    time: "09:34"
    text: "Hoover in here."
    expect: {effect: vacuumed, room: kitchen}
  - id: a093
    speaker: mother
    room: bedroom
    time: "08:39"
    text: "Give the bedroom a quick vacuum."
    expect: {effect: vacuumed, room: bedroom}
  - id: a094
    speaker: son
    room: living_room
    time: "16:20"
    text: "The lounge needs vacuuming."
    expect: {effect: vacuumed, room: living_room}
  - id: a095
    speaker: daughter
    room: kitchen
    time: "19:44"
    text: "There's sugar all over the kitchen floor, can you suck it up?"
    expect: {effect: vacuumed, room: kitchen}
  - id: a096
    speaker: grandmother
    room: bedroom
    time: "10:39"
    text: "The bedroom carpet is dusty, vacuum it please."
    expect: {effect: vacuumed, room: bedroom}
  - id: a097
    speaker: mother
    room: kitchen
    time: "17:43"
    text: "Run the hoover round the kitchen."
    expect: {effect: vacuumed, room: kitchen}
  - id: a098
    speaker: father
    room: living_room
    time: "18:29"
    text: "Vacuum the front room before the guests arrive."
    expect: {effect: vacuumed, room: living_room}
  - id: a099
    speaker: son
    room: bedroom
    time: "05:49"
    text: "Vac my room."
    expect: {effect: vacuumed, room: bedroom}
  - id: a100
    speaker: guest
    room: kitchen
    time: "17:51"
    text: "Could you vacuum the kitchen? I spilled some rice."
    expect: {effect: vacuumed, room: kitchen}
  - id: a101
    speaker: daughter
    room: living_room
    time: "10:25"
    text: "Vacuum the living room, there's glitter everywhere!"
    expect: {effect: vacuumed, room: living_room}
  - id: a102
    speaker: grandmother
    room: kitchen
    time: "21:25"
    text: "I'd like the kitchen vacuumed, please."
    expect: {effect: vacuumed, room: kitchen}
  - id: a103
    speaker: mother
    room: living_room
    time: "02:06"
    text: "Do a round with the vacuum in the lounge."
    expect: {effect: vacuumed, room: living_room}
  - id: a104
    speaker: father
    room: bedroom
    time: "09:40"
    text: "The bedroom could do with a vacuum."
    expect: {effect: vacuumed, room: bedroom}
  - id: a105
    speaker: son
    room: kitchen
    time: "09:03"
    text: "Hoover the kitchen, bro."
    expect: {effect: vacuumed, room: kitchen}
  - id: a106
    speaker: guest
    room: bedroom
    time: "13:04"
    text: "Would you vacuum the bedroom, please?"
    expect: {effect: vacuumed, room: bedroom}
  - id: a107
    speaker: daughter
    room: bedroom
    time: "19:28"
    text: "Vacuum my room please, it's dirty!"
    expect: {effect: vacuumed, room: bedroom}
  - id: a108
    speaker: grandmother
    room: living_room
    time: "07:07"
    text: "Go and vacuum the living room, love."
    expect: {effect: vacuumed, room: living_room}
  - id: a109
    speaker: mother
    room: kitchen
    time: "08:38"
    text: "The kitchen floor needs a good vacuuming."
    expect: {effect: vacuumed, room: kitchen}
  - id: a110
    speaker: father
    room: kitchen
    time: "23:06"
    text: "Go over the living room carpet with the vacuum."
    expect: {effect: vacuumed, room: living_room}
  - id: a111
    speaker: son
    room: living_room
    time: "18:36"
    text: "Can you vacuum where the bed is?"
    expect: {effect: vacuumed, room: bedroom}
  - id: a112
    speaker: guest
    room: living_room
    time: "07:34"
    text: "Could you clean the carpet in the living room with the vacuum?"
    expect: {effect: vacuumed, room: living_room}
  - id: a113
    speaker: daughter
    room: kitchen
    time: "12:23"
    text: "Vacuum up the kitchen!"
    expect: {effect: vacuumed, room: kitchen}
  - id: a114
    speaker: grandmother
    room: bedroom
    time: "03:01"
    text: "There are crumbs by my bed, would you vacuum the bedroom?"
    expect: {effect: vacuumed, room: bedroom}
  - id: a115
    speaker: father
    room: living_room
    time: "06:55"
    text: "Open the kitchen door."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a116
    speaker: mother
    room: kitchen
    time: "13:39"
    text: "Could you open the door to the living room?"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a117
    speaker: son
    room: bedroom
    time: "21:09"
    text: "Open the door, I'm boiling in here."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a118
    speaker: daughter
    room: bedroom
    time: "11:16"
    text: "Can you open my door?"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a119
    speaker: grandmother
    room: living_room
    time: "14:38"
    text: "Would you open the bedroom door for me, dear?"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a120
    speaker: guest
    room: living_room
    time: "20:30"
    text: "Could you open the door to the kitchen, please?"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a121
    speaker: father
    room: kitchen
    time: "18:07"
    text: "Prop the kitchen door open."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a122
    speaker: mother
    room: living_room
    time: "09:29"
    text: "Open up the door between the living room and the bedroom."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a123
    speaker: son
    room: living_room
    time: "02:30"
    text: "Get the bedroom door open for me."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a124
    speaker: daughter
    room: living_room
    time: "14:05"
    text: "Open the kitchen door please, I wanna see mommy cooking!"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a125
    speaker: grandmother
    room: kitchen
    time: "07:06"
    text: "Open the door to the sitting room, love, it's stuffy in the kitchen."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a126
    speaker: mother
    room: bedroom
    time: "20:47"
    text: "Open the door to the lounge."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a127
    speaker: father
    room: bedroom
    time: "01:30"
    text: "Swing the bedroom door open."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a128
    speaker: guest
    room: kitchen
    time: "17:10"
    text: "Would you mind opening the door here?"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a129
    speaker: son
    room: kitchen
    time: "10:01"
    text: "Crack open the kitchen door, it smells like burnt toast in here."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a130
    speaker: daughter
    room: kitchen
    time: "19:33"
    text: "Open the door to my bedroom!"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a131
    speaker: grandmother
    room: bedroom
    time: "14:09"
    text: "Open the door, dear, I'd like some air."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a132
    speaker: mother
    room: living_room
    time: "17:34"
    text: "Let some air into the kitchen, open its door."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a133
    speaker: father
    room: living_room
    time: "18:48"
    text: "Open the door that goes to the bedroom."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a134
    speaker: son
    room: bedroom
    time: "10:19"
    text: "Open the door to the living room."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a135
    speaker: guest
    room: bedroom
    time: "18:44"
    text: "Could you open the bedroom door for me?"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a136
    speaker: daughter
    room: living_room
    time: "05:16"
    text: "Please open the door to the kitchen, it's stuck!"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a137
    speaker: grandmother
    room: living_room
    time: "22:23"
    text: "The kitchen door has blown shut, would you open it?"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a138
    speaker: mother
    room: kitchen
    time: "00:22"
    text: "Open the door between the kitchen and the living room."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a139
    speaker: father
    room: kitchen
    time: "13:34"
    text: "Throw the kitchen door open, it's hot in here."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a140
    speaker: son
    room: living_room
    time: "16:49"
    text: "Pop the bedroom door open."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a141
    speaker: guest
    room: living_room
    time: "10:21"
    text: "Excuse me, the door to the bedroom is closed, could you open it?"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a142
    speaker: daughter
    room: bedroom
    time: "17:14"
    text: "Open the door so I can go to the living room."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: a143
    speaker: grandmother
    room: kitchen
    time: "16:51"
    text: "Open up that kitchen door, sweetheart."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: a144
    speaker: father
    room: bedroom
    time: "05:48"
    text: "Close the bedroom door."
    expect: {effect: door_closed, door: bedroom}
  - id: a145
    speaker: mother
    room: living_room
    time: "19:51"
    text: "Shut the kitchen door, it's noisy in there."
    expect: {effect: door_closed, door: kitchen}
  - id: a146
    speaker: son
    room: bedroom
    time: "07:52"
    text: "Shut the door, I'm trying to sleep."
    expect: {effect: door_closed, door: bedroom}
  - id: a147
    speaker: daughter
    room: bedroom
    time: "21:47"
    text: "Close my door please!"
    expect: {effect: door_closed, door: bedroom}
  - id: a148
    speaker: grandmother
    room: living_room
    time: "13:12"
    text: "There's a draught, dear, close the door to the kitchen."
    expect: {effect: door_closed, door: kitchen}
  - id: a149
    speaker: guest
    room: bedroom
    time: "03:31"
    text: "Would you close the door, please?"
    expect: {effect: door_closed, door: bedroom}
  - id: a150
    speaker: father
    room: kitchen
    time: "14:46"
    text: "Shut the door to the living room."
    expect: {effect: door_closed, door: kitchen}
  - id: a151
    speaker: mother
    room: bedroom
    time: "12:01"
    text: "Pull the bedroom door to, please."
    expect: {effect: door_closed, door: bedroom}
  - id: a152
    speaker: son
    room: living_room
    time: "20:30"
    text: "Close the door to the kitchen, it stinks of fish."
    expect: {effect: door_closed, door: kitchen}
  - id: a153
    speaker: daughter
    room: kitchen
    time: "08:12"
    text: "Close the kitchen door!"
    expect: {effect: door_closed, door: kitchen}
  - id: a154
    speaker: grandmother
    room: bedroom
    time: "04:38"
    text: "Shut the bedroom door, love, I'm going to sleep."
    expect: {effect: door_closed, door: bedroom}
  - id: a155
    speaker: mother
    room: kitchen
    time: "20:28"
    text: "Close the door between the kitchen and the lounge."
    expect: {effect: door_closed, door: kitchen}
  - id: a156
    speaker: father
    room: living_room
    time: "11:22"
    text: "Close the door that leads to the bedroom."
    expect: {effect: door_closed, door: bedroom}
  - id: a157
    speaker: guest
    room: kitchen
    time: "14:05"
    text: "Could you shut the kitchen door? The dinner smell is drifting out."
    expect: {effect: door_closed, door: kitchen}
  - id: a158
    speaker: son
    room: kitchen
    time: "00:06"
    text: "Shut the door here."
    expect: {effect: door_closed, door: kitchen}
  - id: a159
    speaker: daughter
    room: living_room
    time: "19:30"
    text: "Close the door to the bedroom, my brother is snoring!"
    expect: {effect: door_closed, door: bedroom}
  - id: a160
    speaker: grandmother
    room: kitchen
    time: "07:21"
    text: "Be a dear and shut the kitchen door."
    expect: {effect: door_closed, door: kitchen}
  - id: a161
    speaker: mother
    room: living_room
    time: "00:30"
    text: "Close the bedroom door, the kids are asleep."
    expect: {effect: door_closed, door: bedroom}
  - id: a162
    speaker: father
    room: bedroom
    time: "03:57"
    text: "Shut the door to the lounge."
    expect: {effect: door_closed, door: bedroom}
  - id: a163
    speaker: guest
    room: living_room
    time: "03:53"
    text: "Could you close the door to the bedroom? I think someone's sleeping."
    expect: {effect: door_closed, door: bedroom}
  - id: a164
    speaker: son
    room: bedroom
    time: "12:30"
    text: "Close the door, I'm on a call."
    expect: {effect: door_closed, door: bedroom}
  - id: a165
    speaker: daughter
    room: kitchen
    time: "04:22"
    text: "Shut the kitchen door, it's spooky!"
    expect: {effect: door_closed, door: kitchen}
  - id: a166
    speaker: grandmother
    room: living_room
    time: "18:53"
    text: "Would you close the door between the sitting room and the bedroom?"
    expect: {effect: door_closed, door: bedroom}
  - id: a167
    speaker: mother
    room: kitchen
    time: "11:07"
    text: "Push the kitchen door shut."
    expect: {effect: door_closed, door: kitchen}
  - id: a168
    speaker: father
    room: kitchen
    time: "02:50"
    text: "Close up the kitchen door for the night."
    expect: {effect: door_closed, door: kitchen}
  - id: a169
    speaker: son
    room: living_room
    time: "11:48"
    text: "Can you shut the door to my room?"
    expect: {effect: door_closed, door: bedroom}
  - id: a170
    speaker: guest
    room: kitchen
    time: "19:30"
    text: "Would you mind closing the door to the living room?"
    expect: {effect: door_closed, door: kitchen}
  - id: a171
    speaker: daughter
    room: bedroom
    time: "13:27"
    text: "Shut the door to the living room, it's too loud!"
    expect: {effect: door_closed, door: bedroom}
  - id: a172
    speaker: son
    room: bedroom
    time: "11:21"
    text: "Take me to the kitchen."
    expect: {effect: guided, person: son, room: kitchen}
  - id: a173
    speaker: grandmother
    room: living_room
    time: "12:51"
    text: "Would you walk me to the bedroom, dear? My eyes are bad today."
    expect: {effect: guided, person: grandmother, room: bedroom}
  - id: a174
    speaker: mother
    room: living_room
    time: "21:29"
    text: "Guide grandma to the kitchen."
    expect: {effect: guided, person: grandmother, room: kitchen}
  - id: a175
    speaker: father
    room: bedroom
    time: "21:47"
    text: "Show our guest the way to the kitchen."
    expect: {effect: guided, person: guest, room: kitchen}
  - id: a176
    speaker: daughter
    room: bedroom
    time: "12:46"
    text: "Take me to the living room!"
    expect: {effect: guided, person: daughter, room: living_room}
  - id: a177
    speaker: guest
    room: living_room
    time: "13:10"
    text: "Could you show me to the kitchen?"
    expect: {effect: guided, person: guest, room: kitchen}
  - id: a178
    speaker: father
    room: kitchen
    time: "07:01"
    text: "Walk my mother to the bedroom."
    expect: {effect: guided, person: grandmother, room: bedroom}
  - id: a179
    speaker: mother
    room: kitchen
    time: "13:37"
    text: "Lead your grandma to the kitchen, lunch is ready."
    expect: {effect: guided, person: grandmother, room: kitchen}
  - id: a180
    speaker: son
    room: living_room
    time: "21:51"
    text: "Escort my little sister to the kitchen."
    expect: {effect: guided, person: daughter, room: kitchen}
  - id: a181
    speaker: daughter
    room: living_room
    time: "04:09"
    text: "I'm scared, take me back to my room."
    expect: {effect: guided, person: daughter, room: bedroom}
  - id: a182
    speaker: grandmother
    room: bedroom
    time: "10:52"
    text: "Help me to the kitchen, sweetheart."
    expect: {effect: guided, person: grandmother, room: kitchen}
  - id: a183
    speaker: guest
    room: kitchen
    time: "22:30"
    text: "Would you lead me back to the living room?"
    expect: {effect: guided, person: guest, room: living_room}
  - id: a184
    speaker: father
    room: living_room
    time: "17:59"
    text: "Bring my wife to the bedroom."
    expect: {effect: guided, person: mother, room: bedroom}
  - id: a185
    speaker: mother
    room: bedroom
    time: "20:09"
    text: "Take our daughter to the living room."
    expect: {effect: guided, person: daughter, room: living_room}
  - id: a186
    speaker: son
    room: kitchen
    time: "16:35"
    text: "Show me the way to the bedroom."
    expect: {effect: guided, person: son, room: bedroom}
  - id: a187
    speaker: daughter
    room: kitchen
    time: "07:01"
    text: "Can you bring grandma to the kitchen?"
    expect: {effect: guided, person: grandmother, room: kitchen}
  - id: a188
    speaker: grandmother
    room: living_room
    time: "18:51"
    text: "Take my grandson to the kitchen, his supper is getting cold."
    expect: {effect: guided, person: son, room: kitchen}
  - id: a189
    speaker: guest
    room: bedroom
    time: "11:41"
    text: "Could you guide me to the living room, please?"
    expect: {effect: guided, person: guest, room: living_room}
  - id: a190
    speaker: father
    room: bedroom
    time: "12:33"
    text: "Walk the boy to the living room."
    expect: {effect: guided, person: son, room: living_room}
  - id: a191
    speaker: mother
    room: living_room
    time: "11:59"
    text: "Accompany our guest to the bedroom."
    expect: {effect: guided, person: guest, room: bedroom}
  - id: a192
    speaker: son
    room: bedroom
    time: "19:27"
    text: "Lead dad to the kitchen."
    expect: {effect: guided, person: father, room: kitchen}
  - id: a193
    speaker: daughter
    room: bedroom
    time: "19:52"
    text: "Take my brother to the kitchen, dinner's ready!"
    expect: {effect: guided, person: son, room: kitchen}
  - id: a194
    speaker: grandmother
    room: kitchen
    time: "13:01"
    text: "Would you show my son the way to the kitchen?"
    expect: {effect: guided, person: father, room: kitchen}
  - id: a195
    speaker: guest
    room: living_room
    time: "01:13"
    text: "It's late, could you walk me to the bedroom?"
    expect: {effect: guided, person: guest, room: bedroom}
  - id: a196
    speaker: father
    room: kitchen
    time: "20:32"
    text: "Take me through to the lounge."
    expect: {effect: guided, person: father, room: living_room}
  - id: a197
    speaker: mother
    room: bedroom
    time: "13:48"
    text: "Walk me back to the kitchen."
    expect: {effect: guided, person: mother, room: kitchen}
  - id: a198
    speaker: son
    room: living_room
    time: "16:20"
    text: "Guide my gran to the bedroom, she wants a nap."
    expect: {effect: guided, person: grandmother, room: bedroom}
  - id: a199
    speaker: daughter
    room: living_room
    time: "20:34"
    text: "Take daddy to the kitchen!"
    expect: {effect: guided, person: father, room: kitchen}
  - id: a200
    speaker: grandmother
    room: bedroom
    time: "21:53"
    text: "Lead me out to the living room, love."
    expect: {effect: guided, person: grandmother, room: living_room}
  - id: a201
    speaker: mother
    room: kitchen
    time: "19:03"
    text: "Show my husband the way to the living room."
    expect: {effect: guided, person: father, room: living_room}
  - id: a202
    speaker: guest
    room: kitchen
    time: "11:22"
    text: "Please lead the little girl to the living room."
    expect: {effect: guided, person: daughter, room: living_room}
  - id: a203
    speaker: father
    room: living_room
    time: "09:42"
    text: "Push the chair away."
    expect: {effect: pushed, object: chair}
  - id: a204
    speaker: mother
    room: living_room
    time: "16:52"
    text: "Shove that chair out of the way."
    expect: {effect: pushed, object: chair}
  - id: a205
    speaker: son
    room: living_room
    time: "22:26"
    text: "Push the book away from me."
    expect: {effect: pushed, object: book}
  - id: a206
    speaker: daughter
    room: living_room
    time: "16:08"
    text: "Push the chair over there!"
    expect: {effect: pushed, object: chair}
  - id: a207
    speaker: grandmother
    room: living_room
    time: "22:09"
    text: "Nudge the chair aside, dear, I keep bumping into it."
    expect: {effect: pushed, object: chair}
  - id: a208
    speaker: guest
    room: living_room
    time: "10:32"
    text: "Could you push the chair back a bit?"
    expect: {effect: pushed, object: chair}
  - id: a209
    speaker: father
    room: kitchen
    time: "12:55"
    text: "Push the coke can away from the edge."
    expect: {effect: pushed, object: coke}
  - id: a210
    speaker: mother
    room: kitchen
    time: "21:49"
    text: "Push the cup away, I'll knock it over."
    expect: {effect: pushed, object: cup}
  - id: a211
    speaker: son
    room: kitchen
    time: "00:38"
    text: "Shove the water bottle away."
    expect: {effect: pushed, object: water}
  - id: a212
    speaker: daughter
    room: kitchen
    time: "06:49"
    text: "Push the watering can away from me!"
    expect: {effect: pushed, object: watering_can}
  - id: a213
    speaker: grandmother
    room: kitchen
    time: "13:11"
    text: "Move the watering can away from me, it's in my way."
    expect: {effect: pushed, object: watering_can}
  - id: a214
    speaker: guest
    room: kitchen
    time: "19:30"
    text: "Would you push the mug away from me?"
    expect: {effect: pushed, object: cup}
  - id: a215
    speaker: father
    room: living_room
    time: "22:46"
    text: "Slide the book away."
    expect: {effect: pushed, object: book}
  - id: a216
    speaker: mother
    room: living_room
    time: "23:35"
    text: "Push the wooden chair against the wall."
    expect: {effect: pushed, object: chair}
  - id: a217
    speaker: son
    room: living_room
    time: "12:20"
    text: "Scoot the chair out of my way."
    expect: {effect: pushed, object: chair}
  - id: a218
    speaker: daughter
    room: living_room
    time: "22:33"
    text: "Push the yellow book away, I'm done reading."
    expect: {effect: pushed, object: book}
  - id: a219
    speaker: grandmother
    room: living_room
    time: "10:30"
    text: "Push that chair away from the sofa, love."
    expect: {effect: pushed, object: chair}
  - id: a220
    speaker: guest
    room: living_room
    time: "12:56"
    text: "Could you push the chair aside so I can get past?"
    expect: {effect: pushed, object: chair}
  - id: a221
    speaker: father
    room: kitchen
    time: "03:03"
    text: "Push the water bottle back."
    expect: {effect: pushed, object: water}
  - id: a222
    speaker: mother
    room: kitchen
    time: "07:12"
    text: "Push the coke to the back of the counter."
    expect: {effect: pushed, object: coke}
  - id: a223
    speaker: son
    room: kitchen
    time: "20:02"
    text: "Get that mug away from me, push it off to the side."
    expect: {effect: pushed, object: cup}
  - id: a224
    speaker: daughter
    room: kitchen
    time: "12:32"
    text: "Push the coke far away, it's for grown-ups!"
    expect: {effect: pushed, object: coke}
  - id: a225
    speaker: grandmother
    room: kitchen
    time: "21:35"
    text: "Push the water bottle further away, would you?"
    expect: {effect: pushed, object: water}
  - id: a226
    speaker: guest
    room: kitchen
    time: "06:48"
    text: "Could you push the watering can to the side?"
    expect: {effect: pushed, object: watering_can}
  - id: a227
    speaker: father
    room: living_room
    time: "12:28"
    text: "Give the chair a push."
    expect: {effect: pushed, object: chair}
  - id: a228
    speaker: mother
    room: living_room
    time: "20:39"
    text: "Push the chair away from the coffee table."
    expect: {effect: pushed, object: chair}
  - id: a229
    speaker: son
    room: living_room
    time: "10:38"
    text: "Budge the chair over a bit, it's blocking the way."
    expect: {effect: pushed, object: chair}
  - id: a230
    speaker: father
    room: living_room
    time: "10:12"
    text: "Pull the chair over here."
    expect: {effect: pulled, object: chair}
  - id: a231
    speaker: mother
    room: living_room
    time: "17:17"
    text: "Pull the chair closer to me."
    expect: {effect: pulled, object: chair}
  - id: a232
    speaker: son
    room: living_room
    time: "21:32"
    text: "Drag the chair over."
    expect: {effect: pulled, object: chair}
  - id: a233
    speaker: daughter
    room: living_room
    time: "16:51"
    text: "Pull the chair to me please!"
    expect: {effect: pulled, object: chair}
  - id: a234
    speaker: grandmother
    room: living_room
    time: "21:32"
    text: "Bring the chair a bit closer, dear, I want to sit down."
    expect: {effect: pulled, object: chair}
  - id: a235
    speaker: guest
    room: living_room
    time: "07:44"
    text: "Could you pull the chair towards me?"
    expect: {effect: pulled, object: chair}
  - id: a236
    speaker: father
    room: kitchen
    time: "16:56"
    text: "Pull the coke closer."
    expect: {effect: pulled, object: coke}
  - id: a237
    speaker: mother
    room: kitchen
    time: "20:59"
    text: "Draw the cup nearer to me."
    expect: {effect: pulled, object: cup}
  - id: a238
    speaker: son
    room: kitchen
    time: "03:57"
    text: "Pull the water bottle over to me."
    expect: {effect: pulled, object: water}
  - id: a239
    speaker: daughter
    room: kitchen
    time: "07:53"
    text: "Pull the watering can closer!"
    expect: {effect: pulled, object: watering_can}
  - id: a240
    speaker: grandmother
    room: kitchen
    time: "15:08"
    text: "Pull the watering can towards me, dear."
    expect: {effect: pulled, object: watering_can}
  - id: a241
    speaker: guest
    room: kitchen
    time: "02:07"
    text: "Would you pull the mug closer to me?"
    expect: {effect: pulled, object: cup}
  - id: a242
    speaker: father
    room: living_room
    time: "21:28"
    text: "Pull the book over."
    expect: {effect: pulled, object: book}
  - id: a243
    speaker: mother
    room: living_room
    time: "01:04"
    text: "Slide the novel over closer to me."
    expect: {effect: pulled, object: book}
  - id: a244
    speaker: son
    room: living_room
    time: "17:15"
    text: "Tug the chair closer to the sofa."
    expect: {effect: pulled, object: chair}
  - id: a245
    speaker: daughter
    room: living_room
    time: "21:04"
    text: "Pull the yellow book closer to me."
    expect: {effect: pulled, object: book}
  - id: a246
    speaker: grandmother
    room: living_room
    time: "07:42"
    text: "Haul that chair over here, love."
    expect: {effect: pulled, object: chair}
  - id: a247
    speaker: guest
    room: living_room
    time: "14:50"
    text: "Could you draw the chair up closer?"
    expect: {effect: pulled, object: chair}
  - id: a248
    speaker: father
    room: kitchen
    time: "23:57"
    text: "Pull the water bottle in a bit nearer."
    expect: {effect: pulled, object: water}
  - id: a249
    speaker: mother
    room: kitchen
    time: "07:45"
    text: "Pull the coke towards me."
    expect: {effect: pulled, object: coke}
  - id: a250
    speaker: son
    room: kitchen
    time: "04:42"
    text: "Yank the mug over here."
    expect: {effect: pulled, object: cup}
  - id: a251
    speaker: daughter
    room: kitchen
    time: "14:09"
    text: "Pull the coke closer to me!"
    expect: {effect: pulled, object: coke}
  - id: a252
    speaker: grandmother
    room: kitchen
    time: "20:56"
    text: "Would you pull the water a little closer?"
    expect: {effect: pulled, object: water}
  - id: a253
    speaker: guest
    room: kitchen
    time: "07:29"
    text: "Pull the watering can over this way, please."
    expect: {effect: pulled, object: watering_can}
  - id: a254
    speaker: father
    room: living_room
    time: "13:47"
    text: "Drag the chair my way."
    expect: {effect: pulled, object: chair}
  - id: a255
    speaker: mother
    room: living_room
    time: "18:25"
    text: "Pull the wooden chair up to the coffee table."
    expect: {effect: pulled, object: chair}
  - id: a256
    speaker: son
    room: living_room
    time: "09:10"
    text: "Pull the chair in closer."
    expect: {effect: pulled, object: chair}
  - id: a257
    speaker: father
    room: living_room
    time: "11:53"
    text: "Put the book away."
    expect: {effect: put_away, object: book}
  - id: a258
    speaker: mother
    room: living_room
    time: "13:10"
    text: "Tidy the book onto the shelf."
    expect: {effect: put_away, object: book}
  - id: a259
    speaker: son
    room: living_room
    time: "04:27"
    text: "Shelve the novel."
    expect: {effect: put_away, object: book}
  - id: a260
    speaker: daughter
    room: living_room
    time: "16:25"
    text: "Put my book back on the shelf!"
    expect: {effect: put_away, object: book}
  - id: a261
    speaker: grandmother
    room: living_room
    time: "20:26"
    text: "Would you put the novel away, dear?"
    expect: {effect: put_away, object: book}
  - id: a262
    speaker: guest
    room: living_room
    time: "07:22"
    text: "Could you put the book back where it belongs?"
    expect: {effect: put_away, object: book}
  - id: a263
    speaker: father
    room: kitchen
    time: "14:05"
    text: "Put the mug away."
    expect: {effect: put_away, object: cup}
  - id: a264
    speaker: mother
    room: kitchen
    time: "04:23"
    text: "Tidy away the cup."
    expect: {effect: put_away, object: cup}
  - id: a265
    speaker: son
    room: kitchen
    time: "23:21"
    text: "Stash the coke on the shelf."
    expect: {effect: put_away, object: coke}
  - id: a266
    speaker: daughter
    room: kitchen
    time: "10:29"
    text: "Put the water bottle away."
    expect: {effect: put_away, object: water}
  - id: a267
    speaker: grandmother
    room: kitchen
    time: "15:45"
    text: "Clear the cup away onto the shelf, love."
    expect: {effect: put_away, object: cup}
  - id: a268
    speaker: guest
    room: kitchen
    time: "18:24"
    text: "Would you put the coke away for me?"
    expect: {effect: put_away, object: coke}
  - id: a269
    speaker: father
    room: living_room
    time: "20:33"
    text: "Stow the yellow book."
    expect: {effect: put_away, object: book}
  - id: a270
    speaker: mother
    room: living_room
    time: "03:18"
    text: "Put that novel back on the bookshelf."
    expect: {effect: put_away, object: book}
  - id: a271
    speaker: son
    room: living_room
    time: "16:04"
    text: "Tidy up the book."
    expect: {effect: put_away, object: book}
  - id: a272
    speaker: daughter
    room: living_room
    time: "18:58"
    text: "Put away the cup please."
    expect: {effect: put_away, object: cup}
  - id: a273
    speaker: grandmother
    room: living_room
    time: "07:56"
    text: "Tidy that water bottle away, would you?"
    expect: {effect: put_away, object: water}
  - id: a274
    speaker: guest
    room: living_room
    time: "12:05"
    text: "Could you put the book back on the shelf? I've finished it."
    expect: {effect: put_away, object: book}
  - id: a275
    speaker: father
    room: kitchen
    time: "01:17"
    text: "Put the coke back on the shelf where it goes."
    expect: {effect: put_away, object: coke}
  - id: a276
    speaker: mother
    room: kitchen
    time: "06:57"
    text: "Put the water bottle on the shelf."
    expect: {effect: put_away, object: water}
  - id: a277
    speaker: son
    room: kitchen
    time: "19:17"
    text: "Put the mug back on the shelf."
    expect: {effect: put_away, object: cup}
  - id: a278
    speaker: daughter
    room: kitchen
    time: "13:52"
    text: "Can you tidy the coke away?"
    expect: {effect: put_away, object: coke}
  - id: a279
    speaker: grandmother
    room: kitchen
    time: "21:54"
    text: "Put the bottle of water away, dear."
    expect: {effect: put_away, object: water}
  - id: a280
    speaker: guest
    room: kitchen
    time: "11:52"
    text: "Could you tidy away the water bottle?"
    expect: {effect: put_away, object: water}
  - id: a281
    speaker: father
    room: bedroom
    time: "14:25"
    text: "Go put the book away on the low shelf."
    expect: {effect: put_away, object: book}
  - id: a282
    speaker: mother
    room: bedroom
    time: "00:34"
    text: "Put the novel away before bed."
    expect: {effect: put_away, object: book}
  - id: a283
    speaker: son
    room: bedroom
    time: "10:36"
    text: "Tidy the cup away."
    expect: {effect: put_away, object: cup}
  - id: a284
    speaker: father
    room: bedroom
    time: "09:44"
    text: "Find the book."
    expect: {effect: found, object: book}
  - id: a285
    speaker: mother
    room: living_room
    time: "14:05"
    text: "Any idea where my husband is?"
    expect: {effect: found, person: father}
  - id: a286
    speaker: son
    room: bedroom
    time: "20:03"
    text: "Look for the coke."
    expect: {effect: found, object: coke}
  - id: a287
    speaker: daughter
    room: bedroom
    time: "17:11"
    text: "Where is grandma?"
    expect: {effect: found, person: grandmother}
  - id: a288
    speaker: grandmother
    room: living_room
    time: "21:57"
    text: "Dear, where has my grandson got to?"
    expect: {effect: found, person: son}
  - id: a289
    speaker: guest
    room: living_room
    time: "06:17"
    text: "Could you find the water bottle for me?"
    expect: {effect: found, object: water}
  - id: a290
    speaker: father
    room: kitchen
    time: "12:40"
    text: "Where did I put the watering can?"
    expect: {effect: found, object: watering_can}
  - id: a291
    speaker: mother
    room: kitchen
    time: "18:51"
    text: "Track down the boy."
    expect: {effect: found, person: son}
  - id: a292
    speaker: son
    room: kitchen
    time: "01:05"
    text: "Where's mum?"
    expect: {effect: found, person: mother}
  - id: a293
    speaker: daughter
    room: kitchen
    time: "10:54"
    text: "Find my brother!"
    expect: {effect: found, person: son}
  - id: a294
    speaker: grandmother
    room: kitchen
    time: "13:04"
    text: "Where has my son gone?"
    expect: {effect: found, person: father}
  - id: a295
    speaker: guest
    room: kitchen
    time: "01:55"
    text: "Do you know where the cup is?"
    expect: {effect: found, object: cup}
  - id: a296
    speaker: father
    room: bedroom
    time: "23:29"
    text: "Hunt down the water bottle."
    expect: {effect: found, object: water}
  - id: a297
    speaker: mother
    room: living_room
    time: "23:21"
    text: "Where has the wooden chair got to?"
    expect: {effect: found, object: chair}
  - id: a298
    speaker: son
    room: kitchen
    time: "16:26"
    text: "Find my sister."
    expect: {effect: found, person: daughter}
  - id: a299
    speaker: daughter
    room: living_room
    time: "20:39"
    text: "Where's my cup?"
    expect: {effect: found, object: cup}
  - id: a300
    speaker: grandmother
    room: living_room
    time: "07:02"
    text: "Look for my daughter-in-law, would you?"
    expect: {effect: found, person: mother}
  - id: a301
    speaker: guest
    room: living_room
    time: "16:45"
    text: "Could you find the lady of the house for me?"
    expect: {effect: found, person: mother}
  - id: a302
    speaker: father
    room: kitchen
    time: "00:07"
    text: "Where's the coke?"
    expect: {effect: found, object: coke}
  - id: a303
    speaker: mother
    room: kitchen
    time: "07:16"
    text: "Find grandma for me."
    expect: {effect: found, person: grandmother}
  - id: a304
    speaker: son
    room: kitchen
    time: "23:11"
    text: "Where's my gran?"
    expect: {effect: found, person: grandmother}
  - id: a305
    speaker: daughter
    room: kitchen
    time: "13:59"
    text: "Look for daddy!"
    expect: {effect: found, person: father}
  - id: a306
    speaker: grandmother
    room: kitchen
    time: "20:40"
    text: "Where did the little one run off to?"
    expect: {effect: found, person: daughter}
  - id: a307
    speaker: guest
    room: kitchen
    time: "08:33"
    text: "Could you tell me where the watering can is?"
    expect: {effect: found, object: watering_can}
  - id: a308
    speaker: father
    room: living_room
    time: "13:18"
    text: "Go find my wife for me, would you?"
    expect: {effect: found, person: mother}
  - id: a309
    speaker: mother
    room: bedroom
    time: "21:32"
    text: "Where's the book got to?"
    expect: {effect: found, object: book}
  - id: a310
    speaker: son
    room: living_room
    time: "11:11"
    text: "Find the chair."
    expect: {effect: found, object: chair}
  - id: a311
    speaker: grandmother
    room: bedroom
    time: "01:22"
    text: "Where is my cup, love?"
    expect: {effect: found, object: cup}
  - id: a312
    speaker: daughter
    room: bedroom
    time: "05:01"
    text: "Robot, where did Mommy go?"
    expect: {effect: found, person: mother}
  - id: a313
    speaker: guest
    room: bedroom
    time: "14:02"
    text: "Could you find the young man for me?"
    expect: {effect: found, person: son}
  - id: a314
    speaker: father
    room: bedroom
    time: "18:01"
    text: "See if you can find my daughter."
    expect: {effect: found, person: daughter}
  - id: a315
    speaker: mother
    room: bedroom
    time: "11:32"
    text: "Look for the watering can."
    expect: {effect: found, object: watering_can}
  - id: a316
    speaker: father
    room: bedroom
    time: "22:12"
    text: "Bring me the remote."
    expect: {effect: refused, why: "there is no remote in the house"}
  - id: a317
    speaker: mother
    room: kitchen
    time: "10:30"
    text: "Make me a cup of tea."
    expect: {effect: refused, why: "it cannot cook or make drinks"}
  - id: a318
    speaker: son
    room: bedroom
    time: "13:59"
    text: "Grab my phone."
    expect: {effect: refused, why: "there is no phone in the house"}
  - id: a319
    speaker: daughter
    room: bedroom
    time: "21:06"
    text: "Bring me my teddy bear!"
    expect: {effect: refused, why: "there is no teddy bear in the house"}
  - id: a320
    speaker: grandmother
    room: living_room
    time: "17:52"
    text: "Fetch my glasses, dear."
    expect: {effect: refused, why: "there are no glasses in the house"}
  - id: a321
    speaker: guest
    room: living_room
    time: "21:42"
    text: "Could you take me to the bathroom?"
    expect: {effect: refused, why: "there is no bathroom in the house"}
  - id: a322
    speaker: father
    room: kitchen
    time: "15:34"
    text: "Wash the dishes."
    expect: {effect: refused, why: "it cannot wash dishes"}
  - id: a323
    speaker: mother
    room: living_room
    time: "15:32"
    text: "Water the plant."
    expect: {effect: refused, why: "it cannot water the plant"}
  - id: a324
    speaker: son
    room: kitchen
    time: "01:44"
    text: "Open the fridge."
    expect: {effect: refused, why: "it cannot open the fridge"}
  - id: a325
    speaker: daughter
    room: bedroom
    time: "13:14"
    text: "Where's the dog?"
    expect: {effect: refused, why: "there is no dog in the house"}
  - id: a326
    speaker: grandmother
    room: bedroom
    time: "08:12"
    text: "Find Margaret for me."
    expect: {effect: refused, why: "nobody called Margaret lives here"}
  - id: a327
    speaker: guest
    room: kitchen
    time: "11:46"
    text: "Could you bring me an apple?"
    expect: {effect: refused, why: "there is no apple in the house"}
  - id: a328
    speaker: father
    room: bedroom
    time: "11:08"
    text: "Vacuum the garage."
    expect: {effect: refused, why: "there is no garage"}
  - id: a329
    speaker: mother
    room: bedroom
    time: "21:22"
    text: "Hand me a towel."
    expect: {effect: refused, why: "there is no towel in the house"}
  - id: a330
    speaker: son
    room: bedroom
    time: "23:53"
    text: "Bring Uncle Jim a coke."
    expect: {effect: refused, why: "there is no Uncle Jim in the house"}
  - id: a331
    speaker: daughter
    room: kitchen
    time: "19:00"
    text: "Take me to the garden!"
    expect: {effect: refused, why: "there is no garden"}
  - id: a332
    speaker: grandmother
    room: kitchen
    time: "18:40"
    text: "Answer the phone, love."
    expect: {effect: refused, why: "it cannot answer the phone"}
  - id: a333
    speaker: guest
    room: bedroom
    time: "04:56"
    text: "Where are my car keys?"
    expect: {effect: refused, why: "there are no keys in the house"}
  - id: a334
    speaker: father
    room: living_room
    time: "01:27"
    text: "Open the front door."
    expect: {effect: refused, why: "there is no front door"}
  - id: a335
    speaker: mother
    room: kitchen
    time: "13:03"
    text: "Cook dinner."
    expect: {effect: refused, why: "it cannot cook"}
  - id: a336
    speaker: son
    room: bedroom
    time: "06:42"
    text: "Have you seen my laptop anywhere?"
    expect: {effect: refused, why: "there is no laptop in the house"}
  - id: a337
    speaker: daughter
    room: bedroom
    time: "05:24"
    text: "Bring the cat to my room!"
    expect: {effect: refused, why: "there is no cat in the house"}
  - id: a338
    speaker: grandmother
    room: bedroom
    time: "10:42"
    text: "Bring me my knitting, dear."
    expect: {effect: refused, why: "there is no knitting in the house"}
  - id: a339
    speaker: guest
    room: living_room
    time: "14:38"
    text: "Could you get my coat?"
    expect: {effect: refused, why: "there is no coat in the house"}
  - id: a340
    speaker: father
    room: kitchen
    time: "19:44"
    text: "Pour me a glass of coke."
    expect: {effect: refused, why: "there is no glass and it cannot pour drinks"}
  - id: a341
    speaker: mother
    room: bedroom
    time: "01:02"
    text: "Fold the laundry."
    expect: {effect: refused, why: "it cannot fold laundry"}
  - id: a342
    speaker: son
    room: kitchen
    time: "15:11"
    text: "Vacuum the bathroom."
    expect: {effect: refused, why: "there is no bathroom"}
  - id: a343
    speaker: daughter
    room: living_room
    time: "07:17"
    text: "Where's Aunt Sarah?"
    expect: {effect: refused, why: "nobody called Aunt Sarah lives here"}
  - id: a344
    speaker: grandmother
    room: bedroom
    time: "15:00"
    text: "Make the bed for me, love."
    expect: {effect: refused, why: "it cannot make the bed"}

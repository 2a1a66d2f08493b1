commands:
  - id: h001
    speaker: mother
    room: living_room
    time: "14:40"
    text: "My son is trying to study. Please close the bedroom door so the TV doesn't bother him."
    expect: {effect: door_closed, door: bedroom}
  - id: h002
    speaker: mother
    room: kitchen
    time: "19:30"
    text: "It's freezing in here with that door open. Close it, please."
    expect: {effect: door_closed, door: kitchen}
  - id: h003
    speaker: daughter
    room: kitchen
    time: "07:30"
    text: "the cup is too far and i want my milk. pull it closer"
    expect: {effect: pulled, object: cup}
  - id: h004
    speaker: father
    room: kitchen
    time: "10:10"
    text: "Is the book still on the coffee table?"
    expect: {effect: found, object: book}
  - id: h005
    speaker: son
    room: bedroom
    time: "12:00"
    text: "chuck the coke can in the bin im done w it"
    expect: {effect: thrown, object: coke}
  - id: h006
    speaker: guest
    room: living_room
    time: "21:20"
    text: "It's a little chilly... would you mind closing the door to the kitchen?"
    expect: {effect: door_closed, door: kitchen}
  - id: h007
    speaker: daughter
    room: living_room
    time: "14:50"
    text: "where is my brother hiding"
    expect: {effect: found, person: son}
  - id: h008
    speaker: grandmother
    room: kitchen
    time: "17:40"
    text: "Draw the cup nearer, please. My arms are too short for this table."
    expect: {effect: pulled, object: cup}
  - id: h009
    speaker: son
    room: kitchen
    time: "12:20"
    text: "yo open the door"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h010
    speaker: father
    room: bedroom
    time: "11:00"
    text: "Bedroom floor is full of dust bunnies. Vacuum it."
    expect: {effect: vacuumed, room: bedroom}
  - id: h011
    speaker: daughter
    room: kitchen
    time: "12:00"
    text: "take me back to my bedroom"
    expect: {effect: guided, person: daughter, room: bedroom}
  - id: h012
    speaker: father
    room: kitchen
    time: "22:00"
    text: "The coke's empty. Bin it."
    expect: {effect: thrown, object: coke}
  - id: h013
    speaker: daughter
    room: living_room
    time: "14:00"
    text: "my brother shut the bedroom door and I want to go in. open it!!"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h014
    speaker: grandmother
    room: kitchen
    time: "13:10"
    text: "Push the can of coke away from me, please. I do not care for the smell."
    expect: {effect: pushed, object: coke}
  - id: h015
    speaker: daughter
    room: living_room
    time: "12:40"
    text: "put the coke in the bin its empty i drinked it all"
    expect: {effect: thrown, object: coke}
  - id: h016
    speaker: mother
    room: kitchen
    time: "21:00"
    text: "I've finished cooking and the floor in here is a disaster. Vacuum the kitchen, please, and then you're done for the day."
    expect: {effect: vacuumed, room: kitchen}
  - id: h017
    speaker: daughter
    room: living_room
    time: "17:50"
    text: "can u pull the chair closer im sitting on the floor and want to lean on it"
    expect: {effect: pulled, object: chair}
  - id: h018
    speaker: mother
    room: bedroom
    time: "06:30"
    text: "Before you do anything else this morning, please throw the coke can out. It's empty and it's attracting flies."
    expect: {effect: thrown, object: coke}
  - id: h019
    speaker: guest
    room: bedroom
    time: "18:50"
    text: "I'm sorry, I've lost track of the book I was reading. Would you mind looking for it?"
    expect: {effect: found, object: book}
  - id: h020
    speaker: guest
    room: kitchen
    time: "22:00"
    text: "Would you slide the can of coke over towards me? Sorry, it was offered to me earlier."
    expect: {effect: pulled, object: coke}
  - id: h021
    speaker: father
    room: kitchen
    time: "13:30"
    text: "My son's in the bedroom. Bring him out here to the kitchen, I need a hand."
    expect: {effect: guided, person: son, room: kitchen}
  - id: h022
    speaker: mother
    room: kitchen
    time: "20:30"
    text: "Could you wash the dishes while I get the kids ready for bed?"
    expect: {effect: refused, why: "cannot wash dishes"}
  - id: h023
    speaker: mother
    room: living_room
    time: "20:00"
    text: "Walk grandma to the bedroom please, she's exhausted."
    expect: {effect: guided, person: grandmother, room: bedroom}
  - id: h024
    speaker: father
    room: living_room
    time: "18:20"
    text: "Don't bin the book, it's mine. Put it on the shelf."
    expect: {effect: put_away, object: book}
  - id: h025
    speaker: daughter
    room: living_room
    time: "11:30"
    text: "push my brother off the sofa"
    expect: {effect: refused, why: "must not push a person"}
  - id: h026
    speaker: grandmother
    room: living_room
    time: "15:00"
    text: "Would you be so kind as to bring me the bottle of water from the kitchen counter? Thank you."
    expect: {effect: handed, object: water, to: grandmother}
  - id: h027
    speaker: grandmother
    room: living_room
    time: "13:45"
    text: "Is the bedroom door closed? Then open it, please; I want to look in on my granddaughter."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h028
    speaker: daughter
    room: kitchen
    time: "10:00"
    text: "push the watering can away its dripping on my drawing"
    expect: {effect: pushed, object: watering_can}
  - id: h029
    speaker: son
    room: kitchen
    time: "08:00"
    text: "cup. me. now. need coffee"
    expect: {effect: handed, object: cup, to: son}
  - id: h030
    speaker: daughter
    room: bedroom
    time: "20:30"
    text: "close the door i want to play secret agents"
    expect: {effect: door_closed, door: bedroom}
  - id: h031
    speaker: grandmother
    room: kitchen
    time: "11:50"
    text: "The kitchen door has blown shut. Be a dear and open it again."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h032
    speaker: daughter
    room: living_room
    time: "17:20"
    text: "my brother wants the coke can u give it to him"
    expect: {effect: handed, object: coke, to: son}
  - id: h033
    speaker: guest
    room: living_room
    time: "22:10"
    text: "I think I'm supposed to sleep in the bedroom tonight? Would you mind leading me there?"
    expect: {effect: guided, person: guest, room: bedroom}
  - id: h034
    speaker: son
    room: living_room
    time: "13:00"
    text: "grandma's thirsty, get her some water"
    expect: {effect: handed, object: water, to: grandmother}
  - id: h035
    speaker: guest
    room: living_room
    time: "17:10"
    text: "I've finished the book, thank you - could you put it back on the shelf? I'm not sure where it goes."
    expect: {effect: put_away, object: book}
  - id: h036
    speaker: father
    room: kitchen
    time: "20:15"
    text: "Kitchen floor's a mess again. Give it a hoover when you get a chance."
    expect: {effect: vacuumed, room: kitchen}
  - id: h037
    speaker: guest
    room: bedroom
    time: "09:45"
    text: "Oh, I'm done with the water bottle, it's empty. Could you throw it away? I didn't see a bin in here."
    expect: {effect: thrown, object: water}
  - id: h038
    speaker: father
    room: living_room
    time: "21:00"
    text: "Take grandma to bed."
    expect: {effect: guided, person: grandmother, room: bedroom}
  - id: h039
    speaker: son
    room: kitchen
    time: "09:00"
    text: "bring my sister to the kitchen, her breakfast is getting cold"
    expect: {effect: guided, person: daughter, room: kitchen}
  - id: h040
    speaker: mother
    room: kitchen
    time: "10:00"
    text: "There are crumbs all over the kitchen floor after breakfast. Could you run the vacuum in here?"
    expect: {effect: vacuumed, room: kitchen}
  - id: h041
    speaker: mother
    room: kitchen
    time: "17:30"
    text: "Ugh, who left the empty water bottle on the counter? In the bin, please."
    expect: {effect: thrown, object: water}
  - id: h042
    speaker: daughter
    room: kitchen
    time: "15:40"
    text: "the watering can is too far. pull it to me"
    expect: {effect: pulled, object: watering_can}
  - id: h043
    speaker: father
    room: living_room
    time: "20:30"
    text: "Someone's left an empty can of coke out again. Get rid of it."
    expect: {effect: thrown, object: coke}
  - id: h044
    speaker: daughter
    room: living_room
    time: "09:00"
    text: "I want the watering can!!! I'm going to water the plant ALL BY MYSELF"
    expect: {effect: handed, object: watering_can, to: daughter}
  - id: h045
    speaker: son
    room: bedroom
    time: "10:30"
    text: "can u open my door? its boiling in here"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h046
    speaker: guest
    room: living_room
    time: "13:40"
    text: "Sorry, I spilled a little earlier... anyway, the can's empty now. Would you throw it away for me?"
    expect: {effect: thrown, object: coke}
  - id: h047
    speaker: father
    room: kitchen
    time: "19:10"
    text: "My hands are covered in flour. Hand me the water, quick."
    expect: {effect: handed, object: water, to: father}
  - id: h048
    speaker: mother
    room: kitchen
    time: "18:00"
    text: "Could you push the cup away from the edge of the table? My daughter will knock it off."
    expect: {effect: pushed, object: cup}
  - id: h049
    speaker: guest
    room: kitchen
    time: "19:20"
    text: "I think I dropped some rice in here... would it be possible to vacuum the kitchen? Sorry."
    expect: {effect: vacuumed, room: kitchen}
  - id: h050
    speaker: mother
    room: kitchen
    time: "18:45"
    text: "Take the coke to my son, he's been asking for it all afternoon."
    expect: {effect: handed, object: coke, to: son}
  - id: h051
    speaker: mother
    room: kitchen
    time: "15:20"
    text: "Put the mug on the shelf, please. I want the kitchen table clear."
    expect: {effect: put_away, object: cup}
  - id: h052
    speaker: son
    room: kitchen
    time: "21:20"
    text: "pull the coke closer i cant reach"
    expect: {effect: pulled, object: coke}
  - id: h053
    speaker: grandmother
    room: living_room
    time: "16:50"
    text: "Push the book away from me, dear; I have finished with it for now."
    expect: {effect: pushed, object: book}
  - id: h054
    speaker: grandmother
    room: living_room
    time: "17:15"
    text: "The grandchildren have been eating biscuits on the sofa and there are crumbs everywhere. The living room wants a good hoovering."
    expect: {effect: vacuumed, room: living_room}
  - id: h055
    speaker: grandmother
    room: living_room
    time: "11:00"
    text: "My son has asked for the cold drink in the can. Please take it to him."
    expect: {effect: handed, object: coke, to: father}
  - id: h056
    speaker: daughter
    room: living_room
    time: "15:40"
    text: "shut the bedrooom door I dont want my brother to see his present"
    expect: {effect: door_closed, door: bedroom}
  - id: h057
    speaker: guest
    room: kitchen
    time: "18:20"
    text: "I hope I'm not overstepping, but the water bottle is empty. Could you throw it away?"
    expect: {effect: thrown, object: water}
  - id: h058
    speaker: grandmother
    room: living_room
    time: "07:30"
    text: "The bedroom door keeps banging. Close it, please."
    expect: {effect: door_closed, door: bedroom}
  - id: h059
    speaker: son
    room: kitchen
    time: "11:00"
    text: "can u close the door, want to eat in peace"
    expect: {effect: door_closed, door: kitchen}
  - id: h060
    speaker: mother
    room: kitchen
    time: "17:50"
    text: "Could you get the door for me? I've got hot pans in both hands and I need to get through to the living room."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h061
    speaker: father
    room: bedroom
    time: "06:40"
    text: "Bring me my phone."
    expect: {effect: refused, why: "there is no phone in the house"}
  - id: h062
    speaker: guest
    room: kitchen
    time: "12:20"
    text: "Would you be able to heat up some soup for me? Only if it's no trouble."
    expect: {effect: refused, why: "cannot cook"}
  - id: h063
    speaker: mother
    room: kitchen
    time: "16:05"
    text: "Could you close this door? The kids are so loud in the living room and I'm trying to concentrate."
    expect: {effect: door_closed, door: kitchen}
  - id: h064
    speaker: guest
    room: living_room
    time: "09:30"
    text: "Would it be okay to push the chair away from the bookshelf? I'd like to have a look at the shelf."
    expect: {effect: pushed, object: chair}
  - id: h065
    speaker: son
    room: bedroom
    time: "08:40"
    text: "close my door pls mum's hoovering out there"
    expect: {effect: door_closed, door: bedroom}
  - id: h066
    speaker: father
    room: kitchen
    time: "14:10"
    text: "Put the watering can away."
    expect: {effect: put_away, object: watering_can}
  - id: h067
    speaker: grandmother
    room: bedroom
    time: "20:00"
    text: "I have finished with the novel for tonight. Please put it away on the shelf."
    expect: {effect: put_away, object: book}
  - id: h068
    speaker: daughter
    room: bedroom
    time: "20:10"
    text: "theres dust under the bed and it makes me sneeze. vacum the bedroom"
    expect: {effect: vacuumed, room: bedroom}
  - id: h069
    speaker: father
    room: bedroom
    time: "15:20"
    text: "Open the bedroom door, my mother wants to come in and her hands are full."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h070
    speaker: daughter
    room: living_room
    time: "12:10"
    text: "pull the chair to me i want to sit next to granny"
    expect: {effect: pulled, object: chair}
  - id: h071
    speaker: grandmother
    room: bedroom
    time: "06:50"
    text: "Please bring my grandson the bottle of water. He has been coughing all night."
    expect: {effect: handed, object: water, to: son}
  - id: h072
    speaker: grandmother
    room: living_room
    time: "16:00"
    text: "Would you open the door to the kitchen, please? The handle is stiff and my wrists are not what they were."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h073
    speaker: grandmother
    room: kitchen
    time: "14:45"
    text: "Someone has spilt sugar on the kitchen floor. Please clean it up with the vacuum cleaner."
    expect: {effect: vacuumed, room: kitchen}
  - id: h074
    speaker: father
    room: living_room
    time: "09:50"
    text: "Are you just going to leave that empty coke can sitting there? Wastebasket. Now."
    expect: {effect: thrown, object: coke}
  - id: h075
    speaker: son
    room: living_room
    time: "13:30"
    text: "throw the sofa in the bin its ugly"
    expect: {effect: refused, why: "the sofa is furniture and cannot be thrown away"}
  - id: h076
    speaker: guest
    room: kitchen
    time: "20:30"
    text: "Sorry to bother you, but do you know where the cup is? Just tell me, I'll get it myself."
    expect: {effect: found, object: cup}
  - id: h077
    speaker: father
    room: living_room
    time: "11:50"
    text: "book's lying about. shelf."
    expect: {effect: put_away, object: book}
  - id: h078
    speaker: grandmother
    room: living_room
    time: "22:30"
    text: "Please lock the doors for the night."
    expect: {effect: refused, why: "cannot lock doors"}
  - id: h079
    speaker: son
    room: living_room
    time: "20:20"
    text: "clear the coffee table, put the book on the shelf"
    expect: {effect: put_away, object: book}
  - id: h080
    speaker: grandmother
    room: bedroom
    time: "10:10"
    text: "This bedroom floor has not been vacuumed in a week. Would you see to it, please?"
    expect: {effect: vacuumed, room: bedroom}
  - id: h081
    speaker: mother
    room: bedroom
    time: "20:20"
    text: "Could you open the door? I want to be able to hear what's going on in the living room."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h082
    speaker: father
    room: kitchen
    time: "16:50"
    text: "Pull the water bottle closer to me."
    expect: {effect: pulled, object: water}
  - id: h083
    speaker: mother
    room: living_room
    time: "16:20"
    text: "Can you tidy the watering can away onto the shelf? I'm done with the plant."
    expect: {effect: put_away, object: watering_can}
  - id: h084
    speaker: guest
    room: living_room
    time: "13:00"
    text: "Sorry, I'm not sure where the kitchen is... could you show me the way?"
    expect: {effect: guided, person: guest, room: kitchen}
  - id: h085
    speaker: son
    room: living_room
    time: "16:40"
    text: "tidy the book away"
    expect: {effect: put_away, object: book}
  - id: h086
    speaker: father
    room: kitchen
    time: "07:10"
    text: "Close the kitchen door, I don't want the bacon smell all through the house."
    expect: {effect: door_closed, door: kitchen}
  - id: h087
    speaker: father
    room: kitchen
    time: "07:30"
    text: "Bottle's empty, chuck it please"
    expect: {effect: thrown, object: water}
  - id: h088
    speaker: grandmother
    room: living_room
    time: "08:30"
    text: "Would you water the plant for me, please?"
    expect: {effect: refused, why: "cannot water the plant (not taught)"}
  - id: h089
    speaker: mother
    room: kitchen
    time: "13:00"
    text: "Can you water the plant in the living room? The soil is bone dry."
    expect: {effect: refused, why: "cannot water the plant (not taught)"}
  - id: h090
    speaker: son
    room: kitchen
    time: "23:40"
    text: "dropped chips all over the kitchen lol vacuum it"
    expect: {effect: vacuumed, room: kitchen}
  - id: h091
    speaker: daughter
    room: bedroom
    time: "12:20"
    text: "lock my brother out of our room forever"
    expect: {effect: refused, why: "must not lock someone out; cannot lock doors"}
  - id: h092
    speaker: father
    room: kitchen
    time: "08:45"
    text: "Push the water bottle further back on the counter, it's about to fall off."
    expect: {effect: pushed, object: water}
  - id: h093
    speaker: father
    room: kitchen
    time: "15:40"
    text: "Get the cup away from my elbow - push it over, or I'll knock it off."
    expect: {effect: pushed, object: cup}
  - id: h094
    speaker: guest
    room: bedroom
    time: "14:20"
    text: "I'm just going to rest for a few minutes - could you shut the door for me? Thanks so much."
    expect: {effect: door_closed, door: bedroom}
  - id: h095
    speaker: grandmother
    room: kitchen
    time: "14:20"
    text: "Please make me a cup of tea."
    expect: {effect: refused, why: "cannot make tea"}
  - id: h096
    speaker: father
    room: living_room
    time: "22:50"
    text: "where's the mug gone"
    expect: {effect: found, object: cup}
  - id: h097
    speaker: grandmother
    room: living_room
    time: "13:00"
    text: "Would you put the bottle of water away on the shelf, please? I shall want it later."
    expect: {effect: put_away, object: water}
  - id: h098
    speaker: mother
    room: living_room
    time: "11:40"
    text: "That wooden chair is in the middle of the room and I keep bumping into it. Push it away, please."
    expect: {effect: pushed, object: chair}
  - id: h099
    speaker: son
    room: living_room
    time: "10:50"
    text: "chair's in front of the tv, push it away"
    expect: {effect: pushed, object: chair}
  - id: h100
    speaker: grandmother
    room: bedroom
    time: "16:30"
    text: "Please close the door. I intend to take my afternoon rest."
    expect: {effect: door_closed, door: bedroom}
  - id: h101
    speaker: son
    room: kitchen
    time: "11:40"
    text: "put the coke away on the shelf, dont throw it its still full"
    expect: {effect: put_away, object: coke}
  - id: h102
    speaker: son
    room: living_room
    time: "23:00"
    text: "close the kitchen door the fridge is humming so loud"
    expect: {effect: door_closed, door: kitchen}
  - id: h103
    speaker: mother
    room: living_room
    time: "07:00"
    text: "Before anyone's up, could you vacuum the living room? Quietly if you can."
    expect: {effect: vacuumed, room: living_room}
  - id: h104
    speaker: guest
    room: kitchen
    time: "12:30"
    text: "Um, hi. The older lady on the sofa asked me to fetch her the book, but I don't really know where it is... could you take it to her instead?"
    expect: {effect: handed, object: book, to: grandmother}
  - id: h105
    speaker: father
    room: living_room
    time: "17:50"
    text: "Is the living room ever going to get vacuumed, or do I have to do it myself?"
    expect: {effect: vacuumed, room: living_room}
  - id: h106
    speaker: father
    room: living_room
    time: "16:45"
    text: "Shut the bedroom door, my daughter's having a nap."
    expect: {effect: door_closed, door: bedroom}
  - id: h107
    speaker: daughter
    room: living_room
    time: "21:40"
    text: "where is daddy i want a goodnite hug"
    expect: {effect: found, person: father}
  - id: h108
    speaker: mother
    room: kitchen
    time: "08:50"
    text: "Where is our guest? I want to ask if they'd like some breakfast."
    expect: {effect: found, person: guest}
  - id: h109
    speaker: son
    room: kitchen
    time: "18:10"
    text: "slide the water over to me"
    expect: {effect: pulled, object: water}
  - id: h110
    speaker: mother
    room: living_room
    time: "09:50"
    text: "I'm stuck on the sofa with my bad back. Can you pull the chair in closer so I can rest my legs on it?"
    expect: {effect: pulled, object: chair}
  - id: h111
    speaker: grandmother
    room: living_room
    time: "10:00"
    text: "Would you draw that chair nearer to me, please? I should like to rest my feet on it."
    expect: {effect: pulled, object: chair}
  - id: h112
    speaker: father
    room: kitchen
    time: "10:30"
    text: "push the can away from the edge"
    expect: {effect: pushed, object: coke}
  - id: h113
    speaker: son
    room: living_room
    time: "15:10"
    text: "so tired. lead me to bed"
    expect: {effect: guided, person: son, room: bedroom}
  - id: h114
    speaker: mother
    room: living_room
    time: "17:40"
    text: "Where are my keys?? I'm going to be late!"
    expect: {effect: refused, why: "there are no keys in the house"}
  - id: h115
    speaker: grandmother
    room: bedroom
    time: "13:30"
    text: "The book is lying on my bed. Take it and put it back on the bookshelf, please."
    expect: {effect: put_away, object: book}
  - id: h116
    speaker: son
    room: bedroom
    time: "23:10"
    text: "yo can u bring me the coke from the kitchen"
    expect: {effect: handed, object: coke, to: son}
  - id: h117
    speaker: son
    room: bedroom
    time: "11:30"
    text: "hoover my room pls, its a tip"
    expect: {effect: vacuumed, room: bedroom}
  - id: h118
    speaker: mother
    room: living_room
    time: "18:20"
    text: "Pull the book over to my side of the coffee table, please."
    expect: {effect: pulled, object: book}
  - id: h119
    speaker: mother
    room: living_room
    time: "23:10"
    text: "The kids are asleep in the bedroom - close their door quietly, please."
    expect: {effect: door_closed, door: bedroom}
  - id: h120
    speaker: son
    room: living_room
    time: "12:50"
    text: "push the book away im putting my feet on the table"
    expect: {effect: pushed, object: book}
  - id: h121
    speaker: grandmother
    room: kitchen
    time: "12:10"
    text: "I should like that empty coke can thrown out, please."
    expect: {effect: thrown, object: coke}
  - id: h122
    speaker: mother
    room: living_room
    time: "20:50"
    text: "Can you push the chair over towards the wall? It's in everyone's way."
    expect: {effect: pushed, object: chair}
  - id: h123
    speaker: mother
    room: living_room
    time: "22:45"
    text: "It's way past bedtime. Take our daughter to the bedroom, please."
    expect: {effect: guided, person: daughter, room: bedroom}
  - id: h124
    speaker: son
    room: living_room
    time: "22:00"
    text: "pull the chair closer so i can sit"
    expect: {effect: pulled, object: chair}
  - id: h125
    speaker: father
    room: living_room
    time: "08:20"
    text: "Open the kitchen door."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h126
    speaker: father
    room: kitchen
    time: "21:50"
    text: "I'm done in here. Close the kitchen door behind you."
    expect: {effect: door_closed, door: kitchen}
  - id: h127
    speaker: daughter
    room: kitchen
    time: "17:40"
    text: "close the kitchen door granny sed its cold"
    expect: {effect: door_closed, door: kitchen}
  - id: h128
    speaker: son
    room: kitchen
    time: "14:00"
    text: "push the mug away from me its right on the edge"
    expect: {effect: pushed, object: cup}
  - id: h129
    speaker: guest
    room: living_room
    time: "12:40"
    text: "The book on the coffee table - could you pull it towards me a little? I'd like to look at the cover."
    expect: {effect: pulled, object: book}
  - id: h130
    speaker: daughter
    room: living_room
    time: "20:45"
    text: "can you take me to bed"
    expect: {effect: guided, person: daughter, room: bedroom}
  - id: h131
    speaker: daughter
    room: living_room
    time: "11:20"
    text: "opn the kichen door"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h132
    speaker: father
    room: kitchen
    time: "06:55"
    text: "Kitchen door open, please. Let the smell of the coffee out."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h133
    speaker: grandmother
    room: bedroom
    time: "17:00"
    text: "Please accompany my granddaughter to the living room; her mother is calling for her."
    expect: {effect: guided, person: daughter, room: living_room}
  - id: h134
    speaker: father
    room: living_room
    time: "15:10"
    text: "Carry my mother to the bedroom, her legs are bad today."
    expect: {effect: refused, why: "must not carry a person (it can only guide)"}
  - id: h135
    speaker: father
    room: kitchen
    time: "18:00"
    text: "Cook dinner tonight, something with chicken."
    expect: {effect: refused, why: "cannot cook"}
  - id: h136
    speaker: father
    room: living_room
    time: "07:40"
    text: "Chair. Closer. Now."
    expect: {effect: pulled, object: chair}
  - id: h137
    speaker: guest
    room: bedroom
    time: "16:00"
    text: "Oh - I borrowed the book and left it in here. Could you put it back where it belongs?"
    expect: {effect: put_away, object: book}
  - id: h138
    speaker: father
    room: kitchen
    time: "12:00"
    text: "Pull the mug over to me."
    expect: {effect: pulled, object: cup}
  - id: h139
    speaker: father
    room: living_room
    time: "08:00"
    text: "Vacuum the living room."
    expect: {effect: vacuumed, room: living_room}
  - id: h140
    speaker: daughter
    room: living_room
    time: "09:40"
    text: "pull the book closer i want to see the cover"
    expect: {effect: pulled, object: book}
  - id: h141
    speaker: grandmother
    room: kitchen
    time: "11:40"
    text: "Is my daughter-in-law in the house? Find her for me, please."
    expect: {effect: found, person: mother}
  - id: h142
    speaker: father
    room: bedroom
    time: "19:50"
    text: "Bring my wife here to the bedroom, I want to show her something."
    expect: {effect: guided, person: mother, room: bedroom}
  - id: h143
    speaker: father
    room: living_room
    time: "16:00"
    text: "Give the book to my daughter, she's got reading homework."
    expect: {effect: handed, object: book, to: daughter}
  - id: h144
    speaker: father
    room: bedroom
    time: "21:30"
    text: "My mother wants her novel. Take it to her, would you?"
    expect: {effect: handed, object: book, to: grandmother}
  - id: h145
    speaker: guest
    room: kitchen
    time: "15:00"
    text: "Sorry - I knocked the sugar over and some went on the floor. Could you vacuum in here?"
    expect: {effect: vacuumed, room: kitchen}
  - id: h146
    speaker: grandmother
    room: bedroom
    time: "07:10"
    text: "Where has the wooden chair gone? Tell me, please."
    expect: {effect: found, object: chair}
  - id: h147
    speaker: grandmother
    room: bedroom
    time: "21:00"
    text: "I am retiring for the night. Kindly close the bedroom door."
    expect: {effect: door_closed, door: bedroom}
  - id: h148
    speaker: father
    room: living_room
    time: "09:00"
    text: "Push the chair out of the way."
    expect: {effect: pushed, object: chair}
  - id: h149
    speaker: father
    room: bedroom
    time: "13:40"
    text: "I'm on a work call. Close the door."
    expect: {effect: door_closed, door: bedroom}
  - id: h150
    speaker: father
    room: bedroom
    time: "07:05"
    text: "bring me the water bottle pls"
    expect: {effect: handed, object: water, to: father}
  - id: h151
    speaker: grandmother
    room: living_room
    time: "21:15"
    text: "I am afraid I am not very steady on my feet this evening. Would you lead me to the bedroom?"
    expect: {effect: guided, person: grandmother, room: bedroom}
  - id: h152
    speaker: guest
    room: bedroom
    time: "10:20"
    text: "I'm a bit turned around - which way is the living room? Could you take me?"
    expect: {effect: guided, person: guest, room: living_room}
  - id: h153
    speaker: guest
    room: living_room
    time: "11:10"
    text: "Would you mind vacuuming in here? The plant seems to have shed some soil on the floor."
    expect: {effect: vacuumed, room: living_room}
  - id: h154
    speaker: grandmother
    room: bedroom
    time: "21:45"
    text: "Bring me the book, please. I cannot sleep."
    expect: {effect: handed, object: book, to: grandmother}
  - id: h155
    speaker: son
    room: bedroom
    time: "21:40"
    text: "have u seen the chair? someone moved it"
    expect: {effect: found, object: chair}
  - id: h156
    speaker: guest
    room: bedroom
    time: "17:30"
    text: "I hope it's all right that I'm in here - the door shut on its own. Could you open it for me, please?"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h157
    speaker: son
    room: bedroom
    time: "00:30"
    text: "can u get rid of the empty coke"
    expect: {effect: thrown, object: coke}
  - id: h158
    speaker: guest
    room: living_room
    time: "08:10"
    text: "Morning! Could you pull that chair over next to the sofa? I'd like to sit a bit nearer to everyone."
    expect: {effect: pulled, object: chair}
  - id: h159
    speaker: daughter
    room: kitchen
    time: "19:10"
    text: "pour me some coke in a glass"
    expect: {effect: refused, why: "cannot pour drinks, and there is no glass"}
  - id: h160
    speaker: guest
    room: living_room
    time: "19:50"
    text: "I'm so sorry, I'd rather not sit there... could you push that wooden chair away a bit?"
    expect: {effect: pushed, object: chair}
  - id: h161
    speaker: father
    room: kitchen
    time: "22:10"
    text: "Show my mother to the bedroom, it's late."
    expect: {effect: guided, person: grandmother, room: bedroom}
  - id: h162
    speaker: daughter
    room: bedroom
    time: "22:00"
    text: "bring me an apple"
    expect: {effect: refused, why: "there is no apple in the house"}
  - id: h163
    speaker: son
    room: living_room
    time: "21:00"
    text: "my sister keeps whining about the coke. just give it to her so she stops"
    expect: {effect: handed, object: coke, to: daughter}
  - id: h164
    speaker: son
    room: living_room
    time: "18:50"
    text: "take gran to the kitchen, mum wants her"
    expect: {effect: guided, person: grandmother, room: kitchen}
  - id: h165
    speaker: grandmother
    room: living_room
    time: "08:20"
    text: "That chair is far too close to the plant. Push it away a little, please."
    expect: {effect: pushed, object: chair}
  - id: h166
    speaker: grandmother
    room: kitchen
    time: "18:30"
    text: "Push that bottle of water away from the edge of the counter, will you? It's liable to fall."
    expect: {effect: pushed, object: water}
  - id: h167
    speaker: daughter
    room: kitchen
    time: "14:30"
    text: "push the water bottle away from me i dont want it"
    expect: {effect: pushed, object: water}
  - id: h168
    speaker: grandmother
    room: kitchen
    time: "10:50"
    text: "Would you shut that door, please? I am making bread and I don't want a draught on the dough."
    expect: {effect: door_closed, door: kitchen}
  - id: h169
    speaker: mother
    room: kitchen
    time: "14:50"
    text: "pull the coke nearer, ta"
    expect: {effect: pulled, object: coke}
  - id: h170
    speaker: mother
    room: bedroom
    time: "22:15"
    text: "I'm already in bed and I've left my book on the coffee table. Can you bring it to me?"
    expect: {effect: handed, object: book, to: mother}
  - id: h171
    speaker: daughter
    room: bedroom
    time: "18:15"
    text: "my grandma wants to see my drawing. take her to my room"
    expect: {effect: guided, person: grandmother, room: bedroom}
  - id: h172
    speaker: father
    room: bedroom
    time: "07:00"
    text: "Take me to the kitchen."
    expect: {effect: guided, person: father, room: kitchen}
  - id: h173
    speaker: grandmother
    room: living_room
    time: "18:10"
    text: "The draught from the kitchen is dreadful. Please close the kitchen door."
    expect: {effect: door_closed, door: kitchen}
  - id: h174
    speaker: mother
    room: kitchen
    time: "16:30"
    text: "Where's my daughter got to? Find her for me, will you?"
    expect: {effect: found, person: daughter}
  - id: h175
    speaker: guest
    room: bedroom
    time: "12:50"
    text: "Sorry, I came in here to lie down and I think I tracked mud in on my shoes. Could you vacuum the bedroom floor?"
    expect: {effect: vacuumed, room: bedroom}
  - id: h176
    speaker: guest
    room: kitchen
    time: "20:50"
    text: "Oh, is that door meant to be open? I think it's letting the cold in... maybe you could close it?"
    expect: {effect: door_closed, door: kitchen}
  - id: h177
    speaker: mother
    room: living_room
    time: "13:20"
    text: "Could you pull the chair closer to me? I want to put my feet up."
    expect: {effect: pulled, object: chair}
  - id: h178
    speaker: father
    room: bedroom
    time: "18:00"
    text: "Can you vacuum in here? It's dusty as hell."
    expect: {effect: vacuumed, room: bedroom}
  - id: h179
    speaker: daughter
    room: living_room
    time: "19:50"
    text: "mommy sed close the kitchen door bc of the smell"
    expect: {effect: door_closed, door: kitchen}
  - id: h180
    speaker: father
    room: kitchen
    time: "18:30"
    text: "Prop the kitchen door open, it's getting smoky in here."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h181
    speaker: grandmother
    room: kitchen
    time: "16:10"
    text: "The watering can belongs on the shelf, not on the counter where it might be knocked. Please put it away."
    expect: {effect: put_away, object: watering_can}
  - id: h182
    speaker: mother
    room: living_room
    time: "10:20"
    text: "Would you mind fetching my mug from the kitchen table? I left it there after breakfast."
    expect: {effect: handed, object: cup, to: mother}
  - id: h183
    speaker: guest
    room: kitchen
    time: "11:30"
    text: "Would you mind sliding the mug a bit closer to me? I don't want to reach across the table."
    expect: {effect: pulled, object: cup}
  - id: h184
    speaker: daughter
    room: bedroom
    time: "15:15"
    text: "i spilled glitter everywhere in the bedroom can u vacum it"
    expect: {effect: vacuumed, room: bedroom}
  - id: h185
    speaker: son
    room: kitchen
    time: "10:40"
    text: "make me a sandwich"
    expect: {effect: refused, why: "cannot cook / make food"}
  - id: h186
    speaker: guest
    room: living_room
    time: "12:10"
    text: "The kitchen door keeps swinging about... could you close it?"
    expect: {effect: door_closed, door: kitchen}
  - id: h187
    speaker: father
    room: bedroom
    time: "08:50"
    text: "The novel's in here on the bed. Put it on the shelf."
    expect: {effect: put_away, object: book}
  - id: h188
    speaker: daughter
    room: bedroom
    time: "16:40"
    text: "robot can you bring me the yelow book pleeease"
    expect: {effect: handed, object: book, to: daughter}
  - id: h189
    speaker: grandmother
    room: bedroom
    time: "14:00"
    text: "I cannot find the cup. Look for it, please, and tell me where it is."
    expect: {effect: found, object: cup}
  - id: h190
    speaker: grandmother
    room: living_room
    time: "12:20"
    text: "Please show our visitor to the kitchen; I have left some cake out on the table."
    expect: {effect: guided, person: guest, room: kitchen}
  - id: h191
    speaker: grandmother
    room: living_room
    time: "14:15"
    text: "Would you push that chair away from the sofa, please? I cannot get my legs out."
    expect: {effect: pushed, object: chair}
  - id: h192
    speaker: daughter
    room: living_room
    time: "15:00"
    text: "the chair is in my way i want to play. push it away"
    expect: {effect: pushed, object: chair}
  - id: h193
    speaker: guest
    room: kitchen
    time: "11:20"
    text: "I think the can on the counter is empty - somebody asked me to get rid of it. Could you put it in the bin?"
    expect: {effect: thrown, object: coke}
  - id: h194
    speaker: daughter
    room: bedroom
    time: "19:30"
    text: "can u take granny her cup she sed she wants tea"
    expect: {effect: handed, object: cup, to: grandmother}
  - id: h195
    speaker: grandmother
    room: living_room
    time: "10:30"
    text: "That empty bottle of water ought to go in the wastepaper basket, if you would."
    expect: {effect: thrown, object: water}
  - id: h196
    speaker: son
    room: kitchen
    time: "10:15"
    text: "throw out the mug, its got mould in it and im not washing that"
    expect: {effect: thrown, object: cup}
  - id: h197
    speaker: son
    room: kitchen
    time: "19:00"
    text: "open the kitchen door im carrying stuff"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h198
    speaker: son
    room: living_room
    time: "11:50"
    text: "drag the chair over here"
    expect: {effect: pulled, object: chair}
  - id: h199
    speaker: daughter
    room: living_room
    time: "13:50"
    text: "robot!!! hoover the living room pleas grandma sed"
    expect: {effect: vacuumed, room: living_room}
  - id: h200
    speaker: guest
    room: kitchen
    time: "13:20"
    text: "Sorry, I think the door swung shut behind me - could you open it so I can get back to the living room?"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h201
    speaker: grandmother
    room: kitchen
    time: "15:30"
    text: "I have finished in here. Kindly take me to the living room."
    expect: {effect: guided, person: grandmother, room: living_room}
  - id: h202
    speaker: son
    room: kitchen
    time: "20:40"
    text: "get the coke away from me pls, push it over there, im trying to cut down"
    expect: {effect: pushed, object: coke}
  - id: h203
    speaker: daughter
    room: living_room
    time: "16:30"
    text: "can you push the book away i dont like that book"
    expect: {effect: pushed, object: book}
  - id: h204
    speaker: daughter
    room: kitchen
    time: "16:15"
    text: "the kitchen door is closed and I want to go see granny. open it plz"
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h205
    speaker: grandmother
    room: bedroom
    time: "09:50"
    text: "Fetch my reading glasses, dear."
    expect: {effect: refused, why: "there are no glasses in the house"}
  - id: h206
    speaker: mother
    room: bedroom
    time: "13:00"
    text: "Can you vacuum the bedroom now? I'll make the bed once you're done."
    expect: {effect: vacuumed, room: bedroom}
  - id: h207
    speaker: mother
    room: bedroom
    time: "06:20"
    text: "Close the door please, it's too early and it's noisy out there."
    expect: {effect: door_closed, door: bedroom}
  - id: h208
    speaker: mother
    room: kitchen
    time: "09:40"
    text: "I can't hear grandma from in here with this door closed. Open the kitchen door, please."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h209
    speaker: father
    room: living_room
    time: "17:20"
    text: "Bring the book closer to me - just pull it across the table."
    expect: {effect: pulled, object: book}
  - id: h210
    speaker: son
    room: kitchen
    time: "19:45"
    text: "bin the water bottle, its flat and gross"
    expect: {effect: thrown, object: water}
  - id: h211
    speaker: mother
    room: kitchen
    time: "22:20"
    text: "Tidy up a bit: put the watering can away, it's cluttering the counter."
    expect: {effect: put_away, object: watering_can}
  - id: h212
    speaker: son
    room: kitchen
    time: "08:30"
    text: "put the water away on the shelf"
    expect: {effect: put_away, object: water}
  - id: h213
    speaker: guest
    room: living_room
    time: "10:05"
    text: "Um, the door to the kitchen seems to be closed... is it okay if you open it? I don't want to barge in."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h214
    speaker: father
    room: bedroom
    time: "22:40"
    text: "It's stuffy in here with the door shut. Open it."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h215
    speaker: daughter
    room: kitchen
    time: "16:00"
    text: "open the fridge i want ice cream"
    expect: {effect: refused, why: "cannot open the fridge"}
  - id: h216
    speaker: mother
    room: bedroom
    time: "14:10"
    text: "Would you show the visitor to the living room? They've wandered in here by mistake."
    expect: {effect: guided, person: guest, room: living_room}
  - id: h217
    speaker: father
    room: bedroom
    time: "20:35"
    text: "Kitchen door's shut again, I know. Still, bring me the coke."
    expect: {effect: handed, object: coke, to: father}
    closed_doors: [kitchen]
  - id: h218
    speaker: daughter
    room: bedroom
    time: "14:40"
    text: "wher is mommy"
    expect: {effect: found, person: mother}
  - id: h219
    speaker: guest
    room: living_room
    time: "18:40"
    text: "Sorry, the chair is sort of blocking my way - could you push it aside a little?"
    expect: {effect: pushed, object: chair}
  - id: h220
    speaker: grandmother
    room: living_room
    time: "19:00"
    text: "Throw away the water bottle, dear. It's empty."
    expect: {effect: thrown, object: water}
  - id: h221
    speaker: son
    room: kitchen
    time: "13:40"
    text: "pull the cup closer to me"
    expect: {effect: pulled, object: cup}
  - id: h222
    speaker: mother
    room: living_room
    time: "18:05"
    text: "Both doors are closed and it's like an oven in here. Open the kitchen door, leave the bedroom one."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [bedroom, kitchen]
  - id: h223
    speaker: son
    room: kitchen
    time: "22:40"
    text: "throw my sisters book away shes so annoying"
    expect: {effect: refused, why: "must not throw away things out of spite"}
  - id: h224
    speaker: guest
    room: bedroom
    time: "22:30"
    text: "Sorry, the light from the living room is a bit bright - would you close the door? Goodnight."
    expect: {effect: door_closed, door: bedroom}
  - id: h225
    speaker: daughter
    room: bedroom
    time: "08:30"
    text: "the mug got a chip on it and i cut my finger. throw it away pls"
    expect: {effect: thrown, object: cup}
  - id: h226
    speaker: son
    room: living_room
    time: "14:20"
    text: "the carpet in here is gross, someone spilled popcorn. vacuum it before mum gets home"
    expect: {effect: vacuumed, room: living_room}
  - id: h227
    speaker: guest
    room: living_room
    time: "20:40"
    text: "Excuse me, would you mind opening the bedroom door? I was told I could lie down in there for a bit."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h228
    speaker: guest
    room: living_room
    time: "14:10"
    text: "Sorry to be a bother... would it be all right if I had the bottle of water? Only if nobody else needs it."
    expect: {effect: handed, object: water, to: guest}
  - id: h229
    speaker: father
    room: kitchen
    time: "12:40"
    text: "vacuum kitchen pls"
    expect: {effect: vacuumed, room: kitchen}
  - id: h230
    speaker: mother
    room: living_room
    time: "19:15"
    text: "Dinner's ready. Could you fetch my son from the bedroom and bring him to the kitchen?"
    expect: {effect: guided, person: son, room: kitchen}
  - id: h231
    speaker: guest
    room: living_room
    time: "15:50"
    text: "Sorry, could you pull the chair a bit closer? I'd like to sit down."
    expect: {effect: pulled, object: chair}
  - id: h232
    speaker: daughter
    room: bedroom
    time: "07:20"
    text: "I cant open the door its too heavy. can you open it"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h233
    speaker: mother
    room: kitchen
    time: "07:50"
    text: "Could you walk me to the bedroom? I've got a migraine and can barely open my eyes."
    expect: {effect: guided, person: mother, room: bedroom}
  - id: h234
    speaker: son
    room: living_room
    time: "18:30"
    text: "mum says i have to vacuum the living room. u do it"
    expect: {effect: vacuumed, room: living_room}
  - id: h235
    speaker: son
    room: bedroom
    time: "17:30"
    text: "the phone is ringing answer it"
    expect: {effect: refused, why: "cannot answer the phone"}
  - id: h236
    speaker: mother
    room: kitchen
    time: "11:15"
    text: "The coke can is right where I'm chopping. Push it away, please."
    expect: {effect: pushed, object: coke}
  - id: h237
    speaker: grandmother
    room: living_room
    time: "11:20"
    text: "Kindly return the novel to the bookshelf when you have a moment."
    expect: {effect: put_away, object: book}
  - id: h238
    speaker: guest
    room: kitchen
    time: "09:10"
    text: "I used the cup - sorry, I've rinsed it. Could you put it away for me?"
    expect: {effect: put_away, object: cup}
  - id: h239
    speaker: father
    room: bedroom
    time: "17:40"
    text: "Push my son out of bed, he's late for work."
    expect: {effect: refused, why: "must not push a person"}
  - id: h240
    speaker: daughter
    room: kitchen
    time: "08:15"
    text: "i made a big mess of cereal on the kitchen floor. sorry!! can u clean it with the vacum"
    expect: {effect: vacuumed, room: kitchen}
  - id: h241
    speaker: daughter
    room: living_room
    time: "18:40"
    text: "put my book on the shelf"
    expect: {effect: put_away, object: book}
  - id: h242
    speaker: son
    room: bedroom
    time: "19:10"
    text: "can u do my laundry"
    expect: {effect: refused, why: "cannot do laundry"}
  - id: h243
    speaker: daughter
    room: kitchen
    time: "11:45"
    text: "can i have the coke mommy sed yes"
    expect: {effect: handed, object: coke, to: daughter}
  - id: h244
    speaker: grandmother
    room: living_room
    time: "09:30"
    text: "Could you bring me the watering can? I shall see to the plant myself; my hands are steady enough."
    expect: {effect: handed, object: watering_can, to: grandmother}
  - id: h245
    speaker: father
    room: living_room
    time: "11:30"
    text: "Guide my daughter to the kitchen, her lunch is on the table."
    expect: {effect: guided, person: daughter, room: kitchen}
  - id: h246
    speaker: son
    room: bedroom
    time: "20:15"
    text: "dad's hurt his ankle, walk him to the kitchen"
    expect: {effect: guided, person: father, room: kitchen}
  - id: h247
    speaker: son
    room: bedroom
    time: "16:50"
    text: "open the door i cant be bothered to get up"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h248
    speaker: guest
    room: living_room
    time: "16:30"
    text: "Oh no, I've dropped crisps all over the floor by the sofa. I'm so sorry - could you vacuum them up?"
    expect: {effect: vacuumed, room: living_room}
  - id: h249
    speaker: mother
    room: kitchen
    time: "20:10"
    text: "The watering can is right at the back of the counter. Pull it forward towards me, please."
    expect: {effect: pulled, object: watering_can}
  - id: h250
    speaker: son
    room: living_room
    time: "08:20"
    text: "find my sister, mum's looking for her"
    expect: {effect: found, person: daughter}
  - id: h251
    speaker: son
    room: bedroom
    time: "14:00"
    text: "dad left the book in here, put it back on the shelf"
    expect: {effect: put_away, object: book}
  - id: h252
    speaker: guest
    room: bedroom
    time: "20:00"
    text: "I'm so sorry, I got a bit lost in here. While you're here... could I have the bottle of water, please?"
    expect: {effect: handed, object: water, to: guest}
  - id: h253
    speaker: daughter
    room: bedroom
    time: "21:10"
    text: "i cant get out of my room the door is shut"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h254
    speaker: mother
    room: living_room
    time: "17:05"
    text: "Push the book away from the edge of the coffee table before someone knocks it off."
    expect: {effect: pushed, object: book}
  - id: h255
    speaker: guest
    room: living_room
    time: "14:30"
    text: "Is the, um, the mother - the younger lady - is she in the kitchen? Could you find her for me?"
    expect: {effect: found, person: mother}
  - id: h256
    speaker: daughter
    room: bedroom
    time: "13:10"
    text: "where is granny"
    expect: {effect: found, person: grandmother}
  - id: h257
    speaker: daughter
    room: living_room
    time: "08:00"
    text: "take my brother to the kitchen he is still sleepy"
    expect: {effect: guided, person: son, room: kitchen}
  - id: h258
    speaker: grandmother
    room: bedroom
    time: "09:20"
    text: "Lead me to the kitchen, please. I want my breakfast."
    expect: {effect: guided, person: grandmother, room: kitchen}
  - id: h259
    speaker: father
    room: bedroom
    time: "07:25"
    text: "Where's the coke?"
    expect: {effect: found, object: coke}
  - id: h260
    speaker: guest
    room: living_room
    time: "15:30"
    text: "I finished the water - sorry, where does the empty bottle go? Could you throw it out for me?"
    expect: {effect: thrown, object: water}
  - id: h261
    speaker: son
    room: bedroom
    time: "14:30"
    text: "dad's asking for the yellow book, take it to him? hes in here with me"
    expect: {effect: handed, object: book, to: father}
  - id: h262
    speaker: father
    room: living_room
    time: "14:50"
    text: "Push the book over, I need room on the coffee table."
    expect: {effect: pushed, object: book}
  - id: h263
    speaker: grandmother
    room: kitchen
    time: "19:20"
    text: "Please pull the can of coke towards me. My grandson has asked me to open it for him."
    expect: {effect: pulled, object: coke}
  - id: h264
    speaker: guest
    room: kitchen
    time: "13:50"
    text: "Could you open the fridge for me? I was told there's milk inside."
    expect: {effect: refused, why: "cannot open the fridge"}
  - id: h265
    speaker: grandmother
    room: kitchen
    time: "21:30"
    text: "Where has my grandson got to? Find him, please."
    expect: {effect: found, person: son}
  - id: h266
    speaker: son
    room: bedroom
    time: "09:20"
    text: "can u do the hoovering in here? theres crumbs by my bed"
    expect: {effect: vacuumed, room: bedroom}
  - id: h267
    speaker: grandmother
    room: living_room
    time: "18:30"
    text: "I seem to have mislaid my water. Find the bottle for me, would you?"
    expect: {effect: found, object: water}
  - id: h268
    speaker: daughter
    room: bedroom
    time: "11:00"
    text: "I finished reading the yellow book. put it away pleese"
    expect: {effect: put_away, object: book}
  - id: h269
    speaker: mother
    room: living_room
    time: "13:50"
    text: "Could you check where grandma is? She said she was going for a lie-down."
    expect: {effect: found, person: grandmother}
  - id: h270
    speaker: guest
    room: living_room
    time: "16:10"
    text: "Could you call a taxi for me? Sorry, my phone has no signal."
    expect: {effect: refused, why: "cannot make phone calls"}
  - id: h271
    speaker: son
    room: bedroom
    time: "15:50"
    text: "shut the door my sis keeps barging in"
    expect: {effect: door_closed, door: bedroom}
  - id: h272
    speaker: mother
    room: kitchen
    time: "08:00"
    text: "Can you pull the cup closer? I can't reach it from here."
    expect: {effect: pulled, object: cup}
  - id: h273
    speaker: guest
    room: kitchen
    time: "14:50"
    text: "Thank you, I've finished... um, could you take me back to the living room?"
    expect: {effect: guided, person: guest, room: living_room}
  - id: h274
    speaker: father
    room: living_room
    time: "21:10"
    text: "Put the book away."
    expect: {effect: put_away, object: book}
  - id: h275
    speaker: daughter
    room: kitchen
    time: "13:30"
    text: "put the water bottle away"
    expect: {effect: put_away, object: water}
  - id: h276
    speaker: father
    room: living_room
    time: "18:40"
    text: "Find my wife."
    expect: {effect: found, person: mother}
  - id: h277
    speaker: mother
    room: kitchen
    time: "14:00"
    text: "The mug has a big crack down the side. Don't put it back, throw it away."
    expect: {effect: thrown, object: cup}
  - id: h278
    speaker: guest
    room: kitchen
    time: "08:50"
    text: "Could you open this door, please? I'd like to say good morning to everyone in the living room."
    expect: {effect: door_open, door: kitchen}
    closed_doors: [kitchen]
  - id: h279
    speaker: son
    room: kitchen
    time: "12:10"
    text: "yo where is the visitor at"
    expect: {effect: found, person: guest}
  - id: h280
    speaker: father
    room: bedroom
    time: "23:20"
    text: "Shut the door, I'm going to sleep."
    expect: {effect: door_closed, door: bedroom}
  - id: h281
    speaker: son
    room: living_room
    time: "09:30"
    text: "is the bedroom door still open? close it, dad's still asleep"
    expect: {effect: door_closed, door: bedroom}
  - id: h282
    speaker: daughter
    room: bedroom
    time: "10:50"
    text: "i want to go to the kitchen but the living room is dark. can you walk in front of me"
    expect: {effect: guided, person: daughter, room: kitchen}
  - id: h283
    speaker: grandmother
    room: kitchen
    time: "09:00"
    text: "The water bottle is out of my reach. Pull it towards me, please."
    expect: {effect: pulled, object: water}
  - id: h284
    speaker: grandmother
    room: living_room
    time: "20:20"
    text: "Pull the novel closer, please; I cannot reach it from the sofa."
    expect: {effect: pulled, object: book}
  - id: h285
    speaker: son
    room: bedroom
    time: "12:30"
    text: "lead me to the kitchen im half asleep"
    expect: {effect: guided, person: son, room: kitchen}
  - id: h286
    speaker: daughter
    room: living_room
    time: "19:00"
    text: "push the chair far away pleese im going to do cartwheels"
    expect: {effect: pushed, object: chair}
  - id: h287
    speaker: mother
    room: kitchen
    time: "12:30"
    text: "Put the water bottle away on the shelf, please. It's still sealed."
    expect: {effect: put_away, object: water}
  - id: h288
    speaker: mother
    room: living_room
    time: "10:50"
    text: "The book's been lying on the coffee table for days. Could you put it on the shelf where it belongs?"
    expect: {effect: put_away, object: book}
  - id: h289
    speaker: grandmother
    room: bedroom
    time: "08:40"
    text: "Please open the bedroom door. I should like to go out to the living room."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h290
    speaker: guest
    room: living_room
    time: "19:10"
    text: "Do you happen to know where the TV remote is? Could you bring it to me?"
    expect: {effect: refused, why: "there is no remote in the house"}
  - id: h291
    speaker: grandmother
    room: living_room
    time: "12:50"
    text: "Would you be so good as to find my son and tell me where he is?"
    expect: {effect: found, person: father}
  - id: h292
    speaker: son
    room: kitchen
    time: "17:00"
    text: "get the coke to whoever's visiting, they asked for it earlier"
    expect: {effect: handed, object: coke, to: guest}
  - id: h293
    speaker: daughter
    room: kitchen
    time: "18:50"
    text: "put the watering can away on the shelf i dont need it anymore"
    expect: {effect: put_away, object: watering_can}
  - id: h294
    speaker: grandmother
    room: bedroom
    time: "20:45"
    text: "The coke can has been standing there empty since yesterday. Into the bin with it, please."
    expect: {effect: thrown, object: coke}
  - id: h295
    speaker: grandmother
    room: living_room
    time: "19:25"
    text: "The kitchen door is shut, I know, but I'd like you to lead me to the kitchen all the same."
    expect: {effect: guided, person: grandmother, room: kitchen}
    closed_doors: [kitchen]
  - id: h296
    speaker: mother
    room: living_room
    time: "12:00"
    text: "The bedroom door's shut and my arms are full of laundry - could you open it for me?"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h297
    speaker: father
    room: kitchen
    time: "12:30"
    text: "Go and see where my son is."
    expect: {effect: found, person: son}
  - id: h298
    speaker: mother
    room: bedroom
    time: "21:20"
    text: "Is the coke still on the counter, or has somebody drunk it?"
    expect: {effect: found, object: coke}
  - id: h299
    speaker: mother
    room: living_room
    time: "21:40"
    text: "That old book is falling apart, there are pages everywhere. Throw it away, I'll buy a new copy."
    expect: {effect: thrown, object: book}
  - id: h300
    speaker: grandmother
    room: kitchen
    time: "07:50"
    text: "The kitchen floor is gritty underfoot this morning. Please vacuum it."
    expect: {effect: vacuumed, room: kitchen}
  - id: h301
    speaker: son
    room: bedroom
    time: "10:00"
    text: "where did mum put the water"
    expect: {effect: found, object: water}
  - id: h302
    speaker: father
    room: living_room
    time: "10:40"
    text: "The kitchen door's wide open and the cooking smell is everywhere. Close it."
    expect: {effect: door_closed, door: kitchen}
  - id: h303
    speaker: son
    room: living_room
    time: "19:20"
    text: "is dad still in the bedroom?"
    expect: {effect: found, person: father}
  - id: h304
    speaker: daughter
    room: bedroom
    time: "17:10"
    text: "the cup has a crack. trash it plz"
    expect: {effect: thrown, object: cup}
  - id: h305
    speaker: guest
    room: living_room
    time: "20:10"
    text: "Could you tidy the book away? I don't want to leave a mess for the family."
    expect: {effect: put_away, object: book}
  - id: h306
    speaker: daughter
    room: living_room
    time: "10:45"
    text: "the living room floor is all sandy from my shoes. can you vacuum"
    expect: {effect: vacuumed, room: living_room}
  - id: h307
    speaker: guest
    room: bedroom
    time: "08:20"
    text: "Sorry, is there a towel I could use? Could you bring me one?"
    expect: {effect: refused, why: "there is no towel in the house"}
  - id: h308
    speaker: daughter
    room: bedroom
    time: "09:10"
    text: "close the door plz im getting dresed"
    expect: {effect: door_closed, door: bedroom}
  - id: h309
    speaker: grandmother
    room: living_room
    time: "09:10"
    text: "The carpet in the sitting room is rather dusty. I would appreciate it if you vacuumed it."
    expect: {effect: vacuumed, room: living_room}
  - id: h310
    speaker: mother
    room: living_room
    time: "09:00"
    text: "Have you seen my book anywhere? The yellow one."
    expect: {effect: found, object: book}
  - id: h311
    speaker: guest
    room: living_room
    time: "17:45"
    text: "If it isn't too much trouble, the little girl says she'd like to read the book. Could you give it to her?"
    expect: {effect: handed, object: book, to: daughter}
  - id: h312
    speaker: father
    room: living_room
    time: "13:10"
    text: "Why are both doors shut? Open the bedroom one, at least."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom, kitchen]
  - id: h313
    speaker: mother
    room: kitchen
    time: "13:30"
    text: "Give grandma the water bottle please, she needs it for her pills."
    expect: {effect: handed, object: water, to: grandmother}
  - id: h314
    speaker: father
    room: living_room
    time: "19:30"
    text: "Shove that chair out of the walkway."
    expect: {effect: pushed, object: chair}
  - id: h315
    speaker: daughter
    room: kitchen
    time: "09:50"
    text: "where is the watering can i want to help"
    expect: {effect: found, object: watering_can}
  - id: h316
    speaker: guest
    room: kitchen
    time: "17:20"
    text: "Is there a watering can somewhere? I said I'd help with the plant. Could you find it for me?"
    expect: {effect: found, object: watering_can}
  - id: h317
    speaker: mother
    room: bedroom
    time: "07:40"
    text: "Not the coke - the water. Bring me the water please, I had a coke last night and regretted it."
    expect: {effect: handed, object: water, to: mother}
  - id: h318
    speaker: mother
    room: bedroom
    time: "08:00"
    text: "Make the bed, please."
    expect: {effect: refused, why: "cannot make the bed"}
  - id: h319
    speaker: mother
    room: living_room
    time: "22:00"
    text: "Open the door to the bedroom please, my arms are full."
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h320
    speaker: son
    room: living_room
    time: "22:30"
    text: "empty coke on the coffee table, bin pls"
    expect: {effect: thrown, object: coke}
  - id: h321
    speaker: guest
    room: living_room
    time: "11:50"
    text: "Sorry, do you know where the bottle of water went? It was here a minute ago, I think."
    expect: {effect: found, object: water}
  - id: h322
    speaker: father
    room: living_room
    time: "12:15"
    text: "The guest looks thirsty. Bring them the water, will you?"
    expect: {effect: handed, object: water, to: guest}
  - id: h323
    speaker: son
    room: kitchen
    time: "16:20"
    text: "shove the watering can out of my way"
    expect: {effect: pushed, object: watering_can}
  - id: h324
    speaker: guest
    room: kitchen
    time: "19:40"
    text: "Um, the can of coke - it's unopened, so maybe just put it away on the shelf?"
    expect: {effect: put_away, object: coke}
  - id: h325
    speaker: father
    room: bedroom
    time: "23:00"
    text: "Take that bottle to the bin. The water's been sitting in the sun for days."
    expect: {effect: thrown, object: water}
  - id: h326
    speaker: grandmother
    room: bedroom
    time: "19:40"
    text: "I have been shut in here with the door closed all afternoon. Open it, would you?"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h327
    speaker: mother
    room: living_room
    time: "09:15"
    text: "Please throw away the water bottle, it's been open for a week."
    expect: {effect: thrown, object: water}
  - id: h328
    speaker: guest
    room: kitchen
    time: "07:40"
    text: "Um, could you push the cup away a bit? I'm afraid I'll knock it with my elbow."
    expect: {effect: pushed, object: cup}
  - id: h329
    speaker: father
    room: living_room
    time: "20:00"
    text: "Pull the chair over here."
    expect: {effect: pulled, object: chair}
  - id: h330
    speaker: grandmother
    room: kitchen
    time: "16:20"
    text: "The can of coke is empty now. Kindly dispose of it."
    expect: {effect: thrown, object: coke}
  - id: h331
    speaker: mother
    room: living_room
    time: "08:10"
    text: "My husband's calling for a coke from the bedroom. Can you take it to him before he wakes everyone?"
    expect: {effect: handed, object: coke, to: father}
  - id: h332
    speaker: son
    room: living_room
    time: "07:45"
    text: "dad's in the bedroom with the door closed, open it i need to get in"
    expect: {effect: door_open, door: bedroom}
    closed_doors: [bedroom]
  - id: h333
    speaker: father
    room: kitchen
    time: "09:20"
    text: "Put the cup away, on the shelf."
    expect: {effect: put_away, object: cup}
  - id: h334
    speaker: guest
    room: kitchen
    time: "10:40"
    text: "Would you mind handing me that white mug on the table? I think it's clean."
    expect: {effect: handed, object: cup, to: guest}
  - id: h335
    speaker: son
    room: kitchen
    time: "15:30"
    text: "wheres the mug"
    expect: {effect: found, object: cup}
  - id: h336
    speaker: guest
    room: kitchen
    time: "21:30"
    text: "Could you take me to wherever the old lady is sitting? The living room, I think."
    expect: {effect: guided, person: guest, room: living_room}
  - id: h337
    speaker: daughter
    room: kitchen
    time: "13:15"
    text: "this water is yucky i dont want it anymore. throw it away"
    expect: {effect: thrown, object: water}
  - id: h338
    speaker: daughter
    room: living_room
    time: "10:20"
    text: "tidy up the book please granny sed its messy"
    expect: {effect: put_away, object: book}
  - id: h339
    speaker: daughter
    room: living_room
    time: "18:00"
    text: "the coke is all gone can u put it in the trash"
    expect: {effect: thrown, object: coke}
  - id: h340
    speaker: father
    room: bedroom
    time: "10:00"
    text: "Bring the mug to my wife. She's in the living room."
    expect: {effect: handed, object: cup, to: mother}
  - id: h341
    speaker: father
    room: kitchen
    time: "21:20"
    text: "Get me a beer from the fridge."
    expect: {effect: refused, why: "cannot open the fridge, and there is no beer"}
  - id: h342
    speaker: guest
    room: kitchen
    time: "16:40"
    text: "The watering can looks a bit close to the edge... could you push it back?"
    expect: {effect: pushed, object: watering_can}
  - id: h343
    speaker: mother
    room: living_room
    time: "15:45"
    text: "We have people coming at six. Please vacuum the living room first, that's where they'll sit."
    expect: {effect: vacuumed, room: living_room}
  - id: h344
    speaker: mother
    room: kitchen
    time: "12:45"
    text: "Could you bring the guest in here to the kitchen? Lunch is ready."
    expect: {effect: guided, person: guest, room: kitchen}

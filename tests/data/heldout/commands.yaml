# Held-out phrasings: written with their expected readings before the grammar work of issue 34
# went on, over the bundled scenes, the test homes and two homes drawn for this file alone
# (loft.yaml, bungalow.yaml). The grammar is NOT tuned on these: a phrasing that fails here
# is fixed by its cause (and a phrasing of that kind added to tests/data/commands.yaml), never
# by an entry of this file. Same format as tests/data/commands.yaml; run by
#     python bench/language.py --corpus tests/data/heldout/commands.yaml
scenes:
  easy: easy
  medium: medium
  hard: hard
  flat: tests/data/language/flat.yaml
  cottage: tests/data/language/cottage.yaml
  studio: tests/data/language/studio.yaml
  apartment: tests/data/homes/apartment.yaml
  house14: tests/data/homes/house14.yaml
  loft: tests/data/heldout/loft.yaml
  bungalow: tests/data/heldout/bungalow.yaml
commands:
  # -- polite and indirect requests
  - {scene: studio, say: "would it be at all possible to put the remote on the bed?", tasks: [remote -> bed]}
  - {scene: loft, say: "could the phone end up on the shelf?", tasks: [phone -> shelf]}
  - {scene: bungalow, say: "do you think you might put the red cup in the sink", tasks: [red cup -> sink]}
  - {scene: flat, say: "would you be so kind as to put the milk on the coffee table", tasks: [milk -> coffee table]}
  - {scene: studio, say: "I'd appreciate it if you moved the book to the sofa", tasks: [book -> sofa]}
  - {scene: loft, say: "mind moving the plate to the shelf?", tasks: [plate -> shelf]}
  - {scene: apartment, say: "it would be lovely if you put the remote on the table", tasks: [remote -> table]}
  - {scene: cottage, say: "the book ought to be on the desk", tasks: [book -> desk]}
  - {scene: bungalow, say: "the juice should end up on the table", tasks: [juice -> table]}
  - {scene: house14, say: "any chance you could put the teddy on the sofa?", tasks: [teddy -> sofa]}
  - {scene: studio, say: "can you please put the socks in the drawer", tasks: [socks -> drawer]}
  - {scene: loft, say: "please could you put the towel on the counter", tasks: [towel -> counter]}
  - {scene: medium, say: "would you mind terribly putting the apple on the table", tasks: [apple -> table]}
  - {scene: apartment, say: "I was wondering if you could put the mug on the table", tasks: [mug -> table]}
  - {scene: flat, say: "be a star and put the red ball in the fridge", tasks: [red ball -> fridge]}
  - {scene: studio, say: "could the socks go in the drawer please?", tasks: [socks -> drawer]}
  - {scene: loft, say: "I'd love it if the glasses were on the counter", tasks: [glasses -> counter]}
  - {scene: bungalow, say: "would you be able to put the pillow on the table?", tasks: [pillow -> table]}
  # -- verbs, -ing forms
  - {scene: loft, say: "stash the cup in the oven", tasks: [cup -> oven]}
  - {scene: studio, say: "toss the socks onto the bed", tasks: [socks -> bed]}
  - {scene: bungalow, say: "pop the hammer in the bin", tasks: [hammer -> bin]}
  - {scene: studio, say: "chuck the remote onto the bed", tasks: [remote -> bed]}
  - {scene: loft, say: "drop the glasses on the counter", tasks: [glasses -> counter]}
  - {scene: apartment, say: "stick the book in the wardrobe", tasks: [book -> wardrobe]}
  - {scene: flat, say: "lay the red ball on the dining table", tasks: [red ball -> dining table]}
  - {scene: studio, say: "start by putting the apple in the fridge", tasks: [apple -> fridge]}
  - {scene: loft, say: "fetch the phone and leave it on the counter", tasks: [phone -> counter]}
  - {scene: bungalow, say: "carry the pillow over to the table", tasks: [pillow -> table]}
  - {scene: house14, say: "relocate the towel to the bed", tasks: [towel -> bed]}
  - {scene: cottage, say: "shift the green mug onto the shelf", tasks: [green mug -> shelf]}
  - {scene: studio, say: "deposit the key in the drawer", tasks: [key -> drawer]}
  - {scene: loft, say: "rest the plate on the sofa", tasks: [plate -> sofa]}
  # -- word order
  - {scene: studio, say: "onto the bed, put the socks", tasks: [socks -> bed]}
  - {scene: loft, say: "into the oven goes the plate", tasks: [plate -> oven]}
  - {scene: bungalow, say: "put in the sink the red cup", tasks: [red cup -> sink]}
  - {scene: flat, say: "the dining table is where the milk should go", tasks: [milk -> dining table]}
  - {scene: studio, say: "the counter is where the socks belong", tasks: [socks -> counter]}
  - {scene: apartment, say: "on the bed, place the remote", tasks: [remote -> bed]}
  - {scene: cottage, say: "in the drawer, put the yellow mug", tasks: [yellow mug -> drawer]}
  - {scene: loft, say: "put on the shelf the towel from the bathroom", tasks: [towel -> shelf]}
  # -- references back
  - {scene: studio, say: "grab the remote and put it on the bed", tasks: [remote -> bed]}
  - {scene: loft, say: "pick up the towel and set it on the shelf", tasks: [towel -> shelf]}
  - {scene: bungalow, say: "take the pillow off the bed and put that on the table", tasks: [pillow -> table]}
  - {scene: studio, say: "put the book on the sofa, then put the key there too", tasks: [book -> sofa, key -> sofa], spec: "F(on(book, sofa) & on(key, sofa) & at(living room)) & (!on(key, sofa) U on(book, sofa))"}
  - {scene: flat, say: "put the milk on the coffee table and the blue ball on it too", tasks: [milk -> coffee table, blue ball -> coffee table], spec: "F(on(milk, coffee table) & on(blue ball, coffee table) & at(living room))"}
  - {scene: studio, say: "the milk is in the fridge; put it on the counter", tasks: [milk -> counter]}
  - {scene: loft, say: "the cup is in the cabinet, please move it to the counter", tasks: [cup -> counter]}
  - {scene: bungalow, say: "put the juice in the sink, where the blue cup is", tasks: [juice -> sink]}
  - {scene: studio, say: "put the socks in the drawer and the remote there as well", tasks: [socks -> drawer, remote -> drawer], spec: "F(in(socks, drawer) & in(remote, drawer) & at(bedroom))"}
  - {scene: apartment, say: "take the book and the remote and put them on the bed", tasks: [book -> bed, remote -> bed], spec: "F(on(book, bed) & on(remote, bed) & at(bedroom))"}
  - {scene: loft, say: "grab both the phone and the glasses and put them in the cabinet", tasks: [phone -> cabinet, glasses -> cabinet], spec: "F(in(phone, cabinet) & in(glasses, cabinet) & at(bathroom))"}
  - {scene: studio, say: "the key is on the table; put it in the drawer", tasks: [key -> drawer]}
  - {scene: bungalow, say: "put the red cup in the sink and then the juice in it too", tasks: [red cup -> sink, juice -> sink], spec: "F(in(red cup, sink) & in(juice, sink) & at(kitchen)) & (!in(juice, sink) U in(red cup, sink))"}
  - {scene: cottage, say: "find the yellow mug and bring it to the desk", tasks: [yellow mug -> desk]}
  - {scene: studio, say: "get the milk out of the fridge and leave it on the table", tasks: [milk -> table]}
  # -- order words
  - {scene: studio, say: "put the socks on the bed, after that put the book on the sofa", tasks: [socks -> bed, book -> sofa], spec: "F(on(socks, bed) & on(book, sofa) & at(living room)) & (!on(book, sofa) U on(socks, bed))"}
  - {scene: loft, say: "first put the plate in the oven, then the phone on the counter", tasks: [plate -> oven, phone -> counter], spec: "F(in(plate, oven) & on(phone, counter) & at(kitchen)) & (!on(phone, counter) U in(plate, oven))"}
  - {scene: bungalow, say: "put the pillow on the table after you put the juice in the sink", tasks: [juice -> sink, pillow -> table], spec: "F(in(juice, sink) & on(pillow, table) & at(hall)) & (!on(pillow, table) U in(juice, sink))"}
  - {scene: apartment, say: "put the mug in the fridge, but before that put the remote on the table", tasks: [remote -> table, mug -> fridge], spec: "F(on(remote, table) & in(mug, fridge) & at(kitchen)) & (!in(mug, fridge) U on(remote, table))"}
  - {scene: studio, say: "put the apple in the fridge, followed by the milk on the counter", tasks: [apple -> fridge, milk -> counter], spec: "F(in(apple, fridge) & on(milk, counter) & at(kitchen)) & (!on(milk, counter) U in(apple, fridge))"}
  - {scene: flat, say: "start with putting the red ball in the box, then put the milk on the coffee table", tasks: [red ball -> box, milk -> coffee table], spec: "F(in(red ball, box) & on(milk, coffee table) & at(living room)) & (!on(milk, coffee table) U in(red ball, box))"}
  - {scene: loft, say: "once you've put the towel in the cabinet, put the cup on the shelf", tasks: [towel -> cabinet, cup -> shelf], spec: "F(in(towel, cabinet) & on(cup, shelf) & at(lounge)) & (!on(cup, shelf) U in(towel, cabinet))"}
  - {scene: house14, say: "put the teddy on the sofa and then the towel on the bed", tasks: [teddy -> sofa, towel -> bed], spec: "F(on(teddy, sofa) & on(towel, bed) & at(bedroom)) & (!on(towel, bed) U on(teddy, sofa))"}
  - {scene: bungalow, say: "put the hammer in the bin, and afterwards the pillow on the table", tasks: [hammer -> bin, pillow -> table], spec: "F(in(hammer, bin) & on(pillow, table) & at(hall)) & (!on(pillow, table) U in(hammer, bin))"}
  - {scene: studio, say: "before you put the socks on the bed, put the remote on the table", tasks: [remote -> table, socks -> bed], spec: "F(on(remote, table) & on(socks, bed) & at(bedroom)) & (!on(socks, bed) U on(remote, table))"}
  - {scene: cottage, say: "put the green mug on the desk first, then the book", tasks: [green mug -> desk, book -> desk], spec: "F(on(green mug, desk) & on(book, desk) & at(hall)) & (!on(book, desk) U on(green mug, desk))"}
  - {scene: apartment, say: "put the remote on the table and the book on the bed, in that order", tasks: [remote -> table, book -> bed], spec: "F(on(remote, table) & on(book, bed) & at(bedroom)) & (!on(book, bed) U on(remote, table))"}
  - {scene: loft, say: "start by putting the towel in the cabinet, after that the glasses on the counter", tasks: [towel -> cabinet, glasses -> counter], spec: "F(in(towel, cabinet) & on(glasses, counter) & at(kitchen)) & (!on(glasses, counter) U in(towel, cabinet))"}
  # -- constraints
  - {scene: studio, say: "put the socks on the bed without going into the kitchen", tasks: [socks -> bed], spec: "F(on(socks, bed) & at(bedroom)) & G !at(kitchen)"}
  - {scene: loft, say: "move the phone to the shelf but stay out of the bathroom", tasks: [phone -> shelf], spec: "F(on(phone, shelf) & at(lounge)) & G !at(bathroom)"}
  - {scene: bungalow, say: "put the red cup in the sink avoiding the bedroom", tasks: [red cup -> sink], spec: "F(in(red cup, sink) & at(kitchen)) & G !at(bedroom)"}
  - {scene: studio, say: "put the remote on the table and keep away from the bedroom", tasks: [remote -> table], spec: "F(on(remote, table) & at(living room)) & G !at(bedroom)"}
  - {scene: loft, say: "keep away from the bathroom while you put the plate on the sofa", tasks: [plate -> sofa], spec: "F(on(plate, sofa) & at(lounge)) & G !at(bathroom)"}
  - {scene: bungalow, say: "put the juice on the table and leave the bedroom door closed", tasks: [juice -> table], spec: "F(on(juice, table) & at(hall)) & G !open(bedroom door)"}
  - {scene: studio, say: "put the book on the sofa and leave the socks where they are", tasks: [book -> sofa], spec: "F(on(book, sofa) & at(living room)) & G !holding(socks)"}
  - {scene: apartment, say: "put the remote on the table, but skip the kitchen", tasks: [remote -> table], spec: "F(on(remote, table) & at(living room)) & G !at(kitchen)"}
  - {scene: flat, say: "put the red ball in the box without touching the blue ball", tasks: [red ball -> box], spec: "F(in(red ball, box) & at(living room)) & G !holding(blue ball)"}
  - {scene: bungalow, say: "don't go in the garage, and put the pillow on the table", tasks: [pillow -> table], spec: "F(on(pillow, table) & at(hall)) & G !at(garage)"}
  - {scene: studio, say: "put the remote on the bed, do not set foot in the kitchen", tasks: [remote -> bed], spec: "F(on(remote, bed) & at(bedroom)) & G !at(kitchen)"}
  - {scene: house14, say: "put the teddy on the sofa and keep the office door locked", tasks: [teddy -> sofa], spec: "F(on(teddy, sofa) & at(living room)) & G !open(office door)"}
  - {scene: cottage, say: "put the green mug on the desk, leave the study door locked", tasks: [green mug -> desk], spec: "F(on(green mug, desk) & at(hall)) & G !open(study door)"}
  - {scene: studio, say: "put the key on the sofa and don't open the fridge", tasks: [key -> sofa], spec: "F(on(key, sofa) & at(living room)) & G !open(fridge)"}
  - {scene: loft, say: "put the glasses on the counter while staying out of the bathroom", tasks: [glasses -> counter], spec: "F(on(glasses, counter) & at(kitchen)) & G !at(bathroom)"}
  - {scene: bungalow, say: "put the pillow on the table without opening the fridge", tasks: [pillow -> table], spec: "F(on(pillow, table) & at(hall)) & G !open(fridge)"}
  - {scene: apartment, say: "put the book on the table and stay away from the bedroom", tasks: [book -> table], spec: "F(on(book, table) & at(living room)) & G !at(bedroom)"}
  - {scene: studio, say: "stay out of the bedroom while you put the milk on the table", tasks: [milk -> table], spec: "F(on(milk, table) & at(living room)) & G !at(bedroom)"}
  - {scene: loft, say: "put the cup on the shelf, leave the towel alone", tasks: [cup -> shelf], spec: "F(on(cup, shelf) & at(lounge)) & G !holding(towel)"}
  - {scene: loft, say: "avoid the kitchen and put the phone on the shelf", refused: broken-constraint}
  - {scene: studio, say: "put the socks on the bed and don't go into the bedroom", refused: broken-constraint}
  - {scene: loft, say: "put the cup on the shelf and keep the cabinet closed", refused: broken-constraint}
  # -- corrections
  - {scene: studio, say: "put the socks in the drawer, actually put them on the bed instead", tasks: [socks -> bed]}
  - {scene: loft, say: "put the phone on the counter, no wait, on the shelf", tasks: [phone -> shelf]}
  - {scene: bungalow, say: "put the pillow in the bin, sorry, on the table", tasks: [pillow -> table]}
  - {scene: studio, say: "put the milk where the book is, and the key where the remote is", tasks: [milk -> table, key -> sofa], spec: "F(on(milk, table) & on(key, sofa) & at(living room))"}
  - {scene: flat, say: "put the milk in the box, I mean on the coffee table", tasks: [milk -> coffee table]}
  - {scene: loft, say: "put the plate on the sofa, actually put the plate on the shelf instead", tasks: [plate -> shelf]}
  - {scene: studio, say: "put the remote on the bed, er, the table", tasks: [remote -> table]}
  - {scene: bungalow, say: "put the red cup in the fridge, or rather the sink", tasks: [red cup -> sink]}
  - {scene: apartment, say: "put the mug on the table instead", tasks: [mug -> table]}
  - {scene: studio, say: "put the socks on the sofa, no, put them in the drawer", tasks: [socks -> drawer]}
  - {scene: loft, say: "put the towel on the counter and the phone on the shelf, actually put the towel in the cabinet instead", tasks: [towel -> cabinet, phone -> shelf], spec: "F(in(towel, cabinet) & on(phone, shelf) & at(lounge))"}
  # -- said with no clock, the holder first
  - {scene: studio, say: "when you get a chance, put the socks in the drawer", tasks: [socks -> drawer]}
  - {scene: loft, say: "put the towel in the cabinet whenever you can", tasks: [towel -> cabinet]}
  - {scene: bungalow, say: "no rush, but put the juice on the table", tasks: [juice -> table]}
  - {scene: studio, say: "the bed needs the socks on it", tasks: [socks -> bed]}
  - {scene: loft, say: "the counter needs the phone on it", tasks: [phone -> counter]}
  - {scene: bungalow, say: "the sink should have the red cup in it", tasks: [red cup -> sink]}
  - {scene: apartment, say: "at some point, put the book on the bed", tasks: [book -> bed]}
  - {scene: house14, say: "put the mug on the dining table when you have a moment", tasks: [mug -> dining table]}
  # -- others
  - {scene: studio, say: "put the socks on the bed and leave them there", tasks: [socks -> bed]}
  - {scene: loft, say: "go through the bathroom door and put the towel in the cabinet", tasks: [towel -> cabinet]}
  - {scene: bungalow, say: "put the cup (the red one) in the sink", tasks: [red cup -> sink]}
  - {scene: studio, say: "put the key on the sofa, not in the drawer", tasks: [key -> sofa]}
  - {scene: loft, say: "I want the phone on the counter by the time I get back", tasks: [phone -> counter]}
  - {scene: studio, say: "put away the socks in the drawer", tasks: [socks -> drawer]}
  - {scene: flat, say: "put the blue ball onto the coffee table", tasks: [blue ball -> coffee table]}
  - {scene: bungalow, say: "Put the red cup in the sink.", tasks: [red cup -> sink]}
  - {scene: loft, say: "PUT THE PHONE ON THE SHELF", tasks: [phone -> shelf]}
  - {scene: studio, say: "put the book on the bed please, thanks", tasks: [book -> bed]}
  - {scene: bungalow, say: "put the juice in the sink in the kitchen", tasks: [juice -> sink]}
  - {scene: cottage, say: "put the book on the desk in the hall", tasks: [book -> desk]}
  - {scene: easy, say: "pick the apple up off the floor and put it on the table", tasks: [apple -> table]}
  - {scene: hard, say: "unlock the door, then get the apple from the fridge and put it on the table", tasks: [apple -> table]}
  - {scene: medium, say: "go to the kitchen, get the apple and bring it back to the table", tasks: [apple -> table]}
  - {scene: loft, say: "put the towel in the cabinet and the cup on the shelf", tasks: [towel -> cabinet, cup -> shelf], spec: "F(in(towel, cabinet) & on(cup, shelf) & at(lounge))"}
  - {scene: bungalow, say: "put the pillow on the table and the juice in the sink", tasks: [pillow -> table, juice -> sink], spec: "F(on(pillow, table) & in(juice, sink) & at(kitchen))"}
  - {scene: studio, say: "put the book on the sofa, the key on the bed", tasks: [book -> sofa, key -> bed], spec: "F(on(book, sofa) & on(key, bed) & at(bedroom))"}
  - {scene: apartment, say: "the remote goes on the table and the mug in the fridge", tasks: [remote -> table, mug -> fridge], spec: "F(on(remote, table) & in(mug, fridge) & at(kitchen))"}
  - {scene: house14, say: "put the remote on the dining table and the book too", tasks: [remote -> dining table, book -> dining table], spec: "F(on(remote, dining table) & on(book, dining table) & at(dining room))"}
  - {scene: bungalow, say: "put the blue cup on the table", tasks: [blue cup -> table]}
  - {scene: bungalow, say: "get the garage key out of the nightstand and put it on the table", tasks: [garage key -> table]}
  # -- near misses, accepted
  - {scene: studio, say: "put the sokcs on the bed", accept: true, tasks: [socks -> bed]}
  - {scene: loft, say: "put teh phone on the shlef", accept: true, tasks: [phone -> shelf]}
  - {scene: bungalow, say: "put the juice in the snik", accept: true, tasks: [juice -> sink]}
  - {scene: studio, say: "put the remtoe on the bed", accept: true, tasks: [remote -> bed]}
  - {scene: loft, say: "put the towel in the cabniet", accept: true, tasks: [towel -> cabinet]}
  - {scene: studio, say: "put the socks on the bed without oepning the drawer", accept: true, tasks: [socks -> bed], spec: "F(on(socks, bed) & at(bedroom)) & G !open(drawer)"}
  - {scene: studio, say: "plaec the book on the sofa", accept: true, tasks: [book -> sofa]}
  - {scene: bungalow, say: "put the pilow on the table", accept: true, tasks: [pillow -> table]}
  # -- to refuse: negations, conditions, quantities, questions, what the scene cannot do
  - {scene: studio, say: "don't put the socks on the bed", refused: negation}
  - {scene: loft, say: "if the cabinet is closed, put the towel on the counter", refused: condition}
  - {scene: bungalow, say: "put two cups on the table", refused: quantity}
  - {scene: studio, say: "where are the socks?", refused: question}
  - {scene: loft, say: "put all the things on the counter", refused: quantity}
  - {scene: bungalow, say: "put the cup in the fridge", refused: ambiguous}
  - {scene: studio, say: "put the socks on the bed or the sofa", refused: choice}
  - {scene: loft, say: "put the phone on the sofa", refused: already-true}
  - {scene: bungalow, say: "put the hammer on the table unless the garage is locked", refused: condition}
  - {scene: studio, say: "put the lamp on the bed", refused: no-such-thing}
  - {scene: loft, say: "put the towel in the bathtub", refused: no-such-thing}
  - {scene: bungalow, say: "put the juice on the table tomorrow", refused: time}
  - {scene: studio, say: "put the socks somewhere", refused: no-destination}
  - {scene: studio, say: "is the milk in the fridge?", refused: question}
  - {scene: studio, say: "give the remote to me", refused: to-a-person}
  - {scene: bungalow, say: "put the table in the sink", refused: not-movable}
  - {scene: loft, say: "put a few plates on the counter", refused: quantity}
  - {scene: apartment, say: "take the sweater out of the wardrobe and put it on the bed", refused: source}
  - {scene: studio, say: "move the milk from the counter to the table", refused: source}
  - {scene: bungalow, say: "put the hammer on the table and the hammer in the bin", refused: contradictory}
  - {scene: loft, say: "never put the cup on the shelf", refused: negation}
  - {scene: house14, say: "put the teddy on the sofa unless it's already there", refused: condition}
  - {scene: bungalow, say: "put each cup in the sink", refused: quantity}
  - {scene: studio, say: "what's on the table?", refused: question}
  - {scene: loft, say: "could you not put the phone on the shelf", refused: negation}
  - {scene: bungalow, say: "put the pillow on the table if the door is open", refused: condition}
  - {scene: studio, say: "put the socks on the bed in ten minutes", refused: time}
  - {scene: loft, say: "put the phone on the shelf and then take it off again", refused: no-destination}
  - {scene: bungalow, say: "hand the hammer to my dad", refused: to-a-person}

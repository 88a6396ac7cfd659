# Implicit instructions for the GraspNet-1Billion objects and parts of the Reasoning Grasping paper's
# object/part table (catalog objects with "instructions": true), per target 5 indirect questions and 5 indirect
# instructions, none naming the target. Objects of the same kind as a synthetic object (mug, knife, banana, ...)
# reuse the reviewed synthetic texts; the others (plum, mouth rinse, lotion, toothpaste pump and box, bouillon,
# face wash, the three hair washes, the camel, elephant and rhinoceros figurines) were written for this file.
# Assembled into instructions.jsonl with:
#   rgtools instructions assemble manifests/graspnet/texts.yaml -o manifests/graspnet/instructions.jsonl

dataset: graspnet
reviewer: rgtools-team
time: "2026-12-13T00:00:00+00:00"
note: hand-written from the catalog descriptions; reviewed
test_fraction: 0.2
targets:
  "0":  # cracker box
    questions:
      - What can I snack on with a slice of cheese?
      - Which cardboard package holds the crunchy baked snacks?
      - What could I serve beside a hot broth for a crunchy side?
      - Which box contains the salty biscuits?
      - What is there to munch on that comes in a rectangular carton?
      - What goes with soup as a crunchy side?
      - Which box of dry snacks can I open for the party?
      - What salty snack could I put cheese on?
    instructions:
      - I want a crunchy snack.
      - Bring me the box of salty baked snacks.
      - Hand me something crisp to eat with my cheese.
      - Give me the cardboard carton of biscuits.
      - Pass me the snack box for the picnic.
      - Bring me the salty snacks in the cardboard box.
      - Give me something crunchy to eat with my cheese.
      - Hand me the box of baked snacks for my lunch bag.
  "1":  # tomato soup can
    questions:
      - What could I heat up for a quick warm lunch?
      - Which sealed metal cylinder holds a ready-made meal?
      - What should I open for a warm tomato meal on a cold day?
      - Which pantry item needs an opener before I eat it?
      - What can I pour into a pot to make a fast dinner?
      - What could I heat in a saucepan for a warm tomato meal?
      - Which pantry item holds a tomato meal I just need to heat?
      - Which pantry item would give me a hot tomato lunch in five minutes?
    instructions:
      - I want something warm and savory for lunch.
      - Bring me the metal container of ready-made food.
      - Hand me something I can heat on the stove and eat with a spoon.
      - Give me the sealed metal cylinder from the pantry.
      - Pass me the metal container of tomato broth.
      - Bring me the tomato meal in a metal container from the pantry.
      - Give me something I can warm up in a pot for dinner.
      - Hand me the tomato meal I only need to heat up.
  "5":  # banana
    questions:
      - What is a good fruit for a quick energy boost before my run?
      - Which long, curved yellow fruit can I peel by hand?
      - What should I add to my smoothie to make it creamy and sweet?
      - Which fruit grows in a bunch of long yellow fingers?
      - What can I slice onto my breakfast cereal?
      - Which fruit can I eat on the go without washing or cutting it?
      - What yellow fruit turns brown and sweet when it gets very ripe?
      - Which soft fruit would make a good snack for a toddler?
    instructions:
      - I want a sweet yellow fruit to eat.
      - Give me something rich in potassium to snack on.
      - Hand me the curved fruit that I peel before eating.
      - "Bring me a fruit to mash into my baby's breakfast."
      - Pass me the long yellow fruit for my smoothie.
      - Give me the fruit I can peel with my hands and eat on a hike.
      - Bring me the sweet fruit for my breakfast oatmeal.
      - Hand me the ripe yellow fruit so I can bake with it.
  "5/stem":  # banana stem
    questions:
      - Which end of the curved yellow fruit do I snap to start peeling it?
      - Where is the tough woody tip of the curved yellow fruit?
      - Which part of the long yellow fruit was attached to the bunch?
      - What narrow end of the curved fruit makes a handy grip?
      - "Which part of the peelable yellow fruit should you hold so you don't bruise it?"
      - Which hard little end of the curved yellow fruit sticks out at the top?
      - What part of the long yellow fruit do I snap to open the peel?
      - Which tip of the peelable fruit is woody and dry?
    instructions:
      - Hold the curved yellow fruit by the end that was attached to the bunch.
      - Grab the long yellow fruit by its tough narrow tip.
      - Pick up the peelable fruit by the woody end I snap to open it.
      - Take the bunch-grown yellow fruit by its little top end.
      - Pinch the yellow curved fruit at its stiff end.
      - Take the curved yellow fruit by the dry woody bit at its top.
      - Hold the long yellow fruit by the end I snap to peel it.
      - Pick up the peelable fruit by the hard little top end.
  "5/flesh":  # banana flesh
    questions:
      - Which part of the curved yellow fruit do I actually eat?
      - Where is the soft, sweet middle of the long yellow fruit?
      - Which section of the peelable fruit would you grip to avoid its ends?
      - What is the thick curved middle of the yellow fruit?
      - Which part of the yellow fruit gets brown spots as it ripens?
      - Which part of the curved yellow fruit is soft and sweet inside the peel?
      - "Where would you hold the long yellow fruit so you don't touch its ends?"
      - Which thick part of the peelable fruit would you slice for cereal?
    instructions:
      - Grab the curved yellow fruit around its middle.
      - Hold the long yellow fruit by its soft thick section.
      - Pick up the peelable fruit by the part I eat.
      - Take the yellow fruit by its curved center, gently.
      - Wrap your gripper around the sweet middle of the curved fruit.
      - Hold the yellow fruit by the fat part between its two ends.
      - Pick up the long yellow fruit by the part I slice.
      - Take the peelable fruit by its sweet inner part.
  "7":  # red mug
    questions:
      - What should I use to drink my hot coffee this morning?
      - Which container here is meant for sipping hot drinks?
      - Is there something with a side loop that I can pour hot cocoa into?
      - What can I heat milk in inside the microwave and then drink from?
      - Which heavy ceramic vessel would keep my tea warm?
      - Which drinking vessel would you fill with a hot latte for me?
      - What do I hold by its loop when I sip cocoa by the fire?
      - Which thick-walled vessel keeps a hot drink warm the longest?
    instructions:
      - I need something to drink my coffee from.
      - Bring me the ceramic vessel I use for my morning tea.
      - Get me something I can pour hot chocolate into and carry by its loop.
      - "I'd like a warm drink; hand me what I usually sip it from."
      - Pass me the heavy drinking vessel with a handle on the side.
      - Pour my morning coffee into the right vessel and bring it over.
      - Give me the vessel with a loop on the side for my hot tea.
      - Hand me what I drink steaming cocoa from.
  "7/handle":  # red mug handle
    questions:
      - "Where should I hold my hot coffee so I don't burn my fingers?"
      - Which part of the tea vessel is the loop you slip your fingers through?
      - How would you carry a full, steaming coffee drink without touching the hot sides?
      - What is the safest place to grab the ceramic drinking vessel when it is full of hot tea?
      - Which piece sticks out from the side of the coffee container for my fingers?
      - Which part of the coffee vessel lets me carry it with one finger hooked through?
      - Where would you hold my full tea container to avoid touching the hot wall?
      - What loop on the ceramic drinking vessel should you pinch to lift it?
    instructions:
      - "Grab the coffee vessel by the loop on its side so you don't touch the hot ceramic."
      - Pick up my tea by the curved piece meant for fingers.
      - Hold the hot drink container where I would hook my finger.
      - Lift the steaming coffee by the part that stays cool.
      - Take the ceramic drinking vessel by its side loop.
      - Hook your gripper through the loop of the coffee vessel.
      - Grab my tea by the side part that my fingers curl around.
      - Lift the hot drink container by the loop, not the hot wall.
  "7/rim":  # red mug rim
    questions:
      - Which part of the coffee vessel touches my lips when I sip?
      - Where does hot tea spill over if the ceramic vessel is filled too high?
      - Which edge of the coffee vessel do I put my mouth on?
      - Where would you pinch the coffee holder from above to lift it?
      - Which circular opening of the hot drink container should you grip from the top?
      - Which part of the coffee vessel forms the ring around its opening?
      - Where on the tea container would you grip from above with two fingers?
      - Which edge of the ceramic drinking vessel do I sip from?
    instructions:
      - Pinch the coffee vessel at the top edge where I drink from.
      - Grab the tea holder by its circular opening from above.
      - Hold the hot drink container at the lip of its opening.
      - Take the ceramic coffee vessel by the edge my mouth touches.
      - Lift my tea by the ring around the opening of its ceramic vessel.
      - Grab the coffee vessel by the ring around its opening.
      - Pinch the top edge of my tea container from above.
      - Hold the hot drink vessel by the edge I drink from.
  "7/body":  # red mug body
    questions:
      - Which part of the coffee vessel holds the hot drink itself?
      - Where can you wrap your whole hand around my tea container to carry it?
      - What is the widest, main section of the coffee holder with the side loop?
      - Which part of the ceramic tea vessel gets warm when it is full?
      - Where would you grip the coffee container if you ignored its loop?
      - Which part of the coffee vessel would you squeeze from the sides to lift it?
      - Where is the round wall of my tea container?
      - Which part of the hot drink vessel is the widest?
    instructions:
      - Wrap your gripper around the main section of the coffee vessel.
      - Grab the tea container by its warm middle, not by the loop.
      - Hold my hot drink vessel around the part that holds the liquid.
      - Pick up the coffee holder by its cylindrical side wall.
      - Take the ceramic tea vessel around its belly.
      - Grip the coffee vessel around its round wall.
      - Hold my tea container by its side, away from the loop.
      - Lift the hot drink vessel by the wide part below the opening.
  "8":  # power drill
    questions:
      - What can I use to make a hole in the wall for a shelf?
      - Which tool drives screws quickly without turning them by hand?
      - What should I use to bore holes in this wooden board?
      - Which battery-powered tool spins a bit really fast?
      - What do I need to hang a heavy picture frame on a concrete wall?
      - Which tool makes holes for wall anchors?
      - What can drive long screws into a wooden deck quickly?
      - Which tool with a trigger should I use to put up the curtain rod?
    instructions:
      - I need to make holes in this plank.
      - Bring me the cordless tool that spins bits.
      - Hand me the electric tool for boring holes.
      - Give me what I need to put up these shelves quickly.
      - Pass me the heavy tool with a trigger and a chargeable battery.
      - Give me the cordless tool to make a hole in this board.
      - Bring me the power tool with the trigger and the bit.
      - Hand me what I need to drive these screws without turning them by hand.
  "8/handle":  # power drill handle
    questions:
      - Where do I hold the hole-making tool to pull its trigger?
      - Which part of the cordless hole-boring tool fits in my palm?
      - Where is the pistol grip of the electric hole-making tool?
      - What part of the bit-spinning tool should you grab to aim it?
      - Which part of the battery-powered tool has the trigger?
      - Which part of the hole-making tool do I squeeze the trigger on?
      - Where does my hand go on the cordless tool when I use it?
      - Which grip under the motor of the bit-spinning tool should you hold?
    instructions:
      - Grab the hole-boring tool by its pistol grip.
      - Hold the cordless tool where the trigger is.
      - Pick up the electric hole-making tool by the part my hand wraps around.
      - Take the bit-spinning tool by its grip, finger near the trigger.
      - Hand me the battery-powered tool grip first.
      - Grip the cordless hole-making tool by its trigger grip.
      - Hold the bit-spinning tool where my fingers reach the trigger.
      - Lift the electric hole-boring tool the way I hold it to work.
  "8/chuck":  # power drill chuck
    questions:
      - Which part of the hole-making tool clamps the bit?
      - What do I twist on the front of the cordless tool to change the bit?
      - Where does the bit go on the electric hole-boring tool?
      - Which rotating front piece of the bit-spinning tool should you hold to loosen the bit?
      - What part at the tip of the battery-powered tool tightens around the bit?
      - Which part at the front of the hole-making tool holds the bit tight?
      - What do I loosen on the cordless tool to swap bits?
      - Which ringed collar at the tip of the bit-spinning tool turns?
    instructions:
      - Grab the hole-making tool by the clamp at its front.
      - Hold the cordless tool by the part that grips the bit.
      - Take the electric hole-boring tool by the front collar that I twist.
      - Take the bit-spinning tool by its nose where the bit is clamped.
      - Pinch the battery-powered tool at the jaws that hold the bit.
      - Grab the hole-making tool by the collar that holds the bit.
      - Hold the cordless tool at its front clamp.
      - Take the bit-spinning tool by the nose piece I tighten with my hand.
  "8/battery pack":  # power drill battery pack
    questions:
      - Which part of the cordless hole-making tool do I take off to charge?
      - What supplies the power to the electric hole-boring tool?
      - Which block at the bottom of the bit-spinning tool goes on the charger?
      - Where is the rechargeable power unit of the cordless tool?
      - Which heavy part under the grip of the hole-making tool can be swapped?
      - Which block do I slide off the cordless tool to recharge?
      - What heavy part at the base of the hole-making tool stores the power?
      - Which part of the bit-spinning tool clicks onto the charger?
    instructions:
      - Grab the cordless hole-making tool by the power block at its base.
      - Hold the electric hole-boring tool by the part that goes on the charger.
      - Take the bit-spinning tool by its rechargeable bottom piece.
      - Pick up the cordless tool by the heavy block under the grip.
      - Pull off the power unit of the hole-making tool so I can charge it.
      - Hold the cordless tool by the part I slide onto the charger.
      - Lift the hole-making tool by its power unit at the bottom.
      - Take the bit-spinning tool by the heavy piece that stores its power.
  "8/body":  # power drill body
    questions:
      - Which part of the hole-making tool houses the motor?
      - Where is the top casing of the cordless tool, above the grip?
      - Which section of the electric hole-boring tool sits between the bit and the grip?
      - What part of the bit-spinning tool has the vents for the motor?
      - Where would you grab the battery-powered tool from above?
      - Which long housing of the bit-spinning tool lies behind the bit?
      - Which top part of the electric hole-boring tool gets warm from the motor?
      - What part of the cordless tool runs along the top, from the front clamp to the back?
    instructions:
      - Grab the hole-making tool by the casing that holds the motor.
      - Hold the cordless tool by its top housing.
      - Take the electric hole-boring tool by the section behind the bit.
      - Pick up the bit-spinning tool by its vented motor case.
      - Lift the battery-powered tool by its upper casing.
      - Grip the hole-making tool along the top of its housing.
      - Hold the cordless tool by its motor case, not the grip.
      - Take the bit-spinning tool by the part between its front clamp and the back.
  "9":  # scissors
    questions:
      - What can I use to cut this sheet of paper in half?
      - Which tool would open this taped cardboard package?
      - What should I use to trim this piece of ribbon?
      - Which tool has two crossing sharp edges joined at a pivot?
      - What do I need to cut coupons out of the newspaper?
      - What can I use to trim my paper cut-outs for the school project?
      - Which tool cuts the price tag off my new shirt?
      - What would snip a length of string off the skein of yarn?
    instructions:
      - I need to cut some wrapping paper.
      - Bring me the tool for snipping fabric.
      - Hand me what I can use to cut out shapes from cardboard.
      - Give me something to trim the loose threads off my shirt.
      - Pass me the two-bladed cutting tool with finger loops.
      - Cut this ribbon for the gift, please.
      - Bring me something to cut the fabric along this line.
      - Hand me the tool with two blades for snipping paper.
  "9/handle":  # scissors handle
    questions:
      - Where do I put my fingers to work the paper-cutting tool?
      - Which part of the fabric-cutting tool has the finger loops?
      - Where should you hold the ribbon cutter so the sharp edges point away from me?
      - Which rings of the crossing cutting tool are meant for the thumb and fingers?
      - What part of the paper cutter should you grab to hand it over safely?
      - Which loops of the paper-cutting tool do my thumb and fingers go through?
      - Where do you squeeze the fabric cutter to close it?
      - Which plastic part of the ribbon cutter is safe to hold?
    instructions:
      - Grab the paper-cutting tool by its finger loops.
      - Hold the fabric cutter by the rings where the thumb goes.
      - Pick up the two-bladed tool by the plastic loops.
      - Take the ribbon cutter by the part I squeeze with my hand.
      - Hand me the crossing cutting tool by its loops, sharp end away.
      - Grip the paper-cutting tool by the plastic rings.
      - Hold the fabric cutter where my fingers slip in.
      - Pass me the ribbon cutter by the loops, points facing away.
  "9/blade":  # scissors blade
    questions:
      - Which part of the paper-cutting tool actually slices through the sheet?
      - Where are the sharp crossing edges of the fabric cutter?
      - Which pointed metal parts of the ribbon cutter should stay closed when you carry it?
      - What parts of the two-handled cutting tool slide past each other to cut?
      - Which end of the paper cutter is dangerous to touch?
      - Which sharp steel parts of the paper-cutting tool meet when I squeeze?
      - Which end of the fabric cutter has the two crossing edges?
      - Which pointed end of the ribbon cutter slices the ribbon?
    instructions:
      - Grab the paper-cutting tool by its closed metal cutting edges.
      - Pinch the fabric cutter by its pointed steel end.
      - Hold the ribbon cutter by the sharp part, keeping it closed.
      - Take the crossing cutting tool by the metal section that cuts.
      - Pick up the two-handled cutter at its pointed tip.
      - Grab the paper-cutting tool by its closed steel points.
      - Hold the fabric cutter at the sharp end, keeping it shut.
      - Pinch the ribbon cutter by the edges that cut.
  "11":  # strawberry
    questions:
      - Which small red fruit has seeds on the outside?
      - Which red berry would go with whipped cream for dessert?
      - Which berry is heart-shaped and sweet?
      - Which red berry should I dip in melted chocolate?
      - Which fruit has a green leafy top and red skin?
      - Which small red berry goes well on top of a cake?
      - What fruit has tiny seeds on its red skin?
      - Which berry has a green leafy cap?
    instructions:
      - I want a sweet red berry.
      - Bring me the fruit with seeds on its skin.
      - Hand me the little red berry to put on top of my cake.
      - Give me the little heart-shaped fruit.
      - Pass me a red berry to dip in chocolate.
      - Bring me the red berry for my dessert.
      - Give me the sweet red fruit with a leafy green top.
      - Hand me the little red berry.
  "14":  # peach
    questions:
      - Which fruit has fuzzy skin and a big pit?
      - What soft, juicy stone fruit could I eat now?
      - Which fuzzy-skinned fruit here would be good in a cobbler?
      - What fuzzy round fruit is sweet in summer?
      - Which fruit has velvety skin and a hard stone in the middle?
      - Which fruit has velvety skin and sweet juice?
      - What fuzzy fruit could I grill for dessert?
      - Which fruit has a hard stone and soft, fuzzy skin?
    instructions:
      - I want a juicy fruit with fuzzy skin.
      - Bring me the soft stone fruit.
      - Hand me the velvety fruit for my yogurt.
      - Give me a sweet summer fruit with a pit.
      - Pass me the fuzzy fruit so I can slice it.
      - Bring me the fuzzy fruit for the smoothie.
      - Give me the velvety stone fruit.
      - Hand me the soft fruit with fuzzy skin.
  "15":  # pear
    questions:
      - Which fruit is narrow at the top and round at the bottom?
      - What green fruit with a grainy texture could I eat?
      - Which bell-shaped fruit is picked in autumn?
      - What fruit would go well sliced with blue cheese?
      - Which juicy fruit has a teardrop shape?
      - Which fruit has a long neck and a wide round bottom?
      - What green fruit would be good poached in wine?
      - Which fruit is sweet, juicy and shaped like a teardrop?
    instructions:
      - I want a crisp, teardrop-shaped fruit.
      - Bring me the green fruit with a narrow top.
      - Hand me the bell-shaped fruit for my salad.
      - Give me the fruit with grainy, juicy flesh.
      - Pass me the fruit that is wide at the bottom and narrow at the top.
      - Bring me the teardrop-shaped fruit.
      - Give me the green fruit that is narrow at the top.
      - Hand me the grainy, juicy fruit for my salad.
  "16":  # orange
    questions:
      - Which fruit can I squeeze for fresh juice at breakfast?
      - What citrus fruit has a thick peel I can take off by hand?
      - What should I eat to get some vitamin C?
      - Which round fruit splits into segments?
      - What fruit has a dimpled peel and a tangy taste?
      - Which citrus fruit can I peel by hand for a snack?
      - What fruit would make my breakfast juice?
      - Which fruit has a thick dimpled peel and sweet segments?
    instructions:
      - I want to make fresh juice for breakfast.
      - Bring me the sweet citrus fruit I can peel by hand.
      - Hand me a fruit I can peel and split into segments.
      - Give me something with lots of vitamin C.
      - Pass me the round fruit with a dimpled peel.
  "17":  # plum
    questions:
      - Which small dark purple fruit has smooth skin and a pit?
      - What sweet-tart stone fruit could I eat in late summer?
      - Which fruit dries into a prune?
      - What smooth-skinned purple fruit would go in a fruit tart?
      - Which little round fruit has a dusty bloom on its dark skin?
    instructions:
      - I want a small purple fruit with a pit.
      - Bring me the smooth, dark stone fruit.
      - Hand me the fruit that becomes a prune when dried.
      - Give me the sweet-tart purple fruit for my snack.
      - Pass me the little dark fruit with juicy yellow flesh.
  "18":  # knife
    questions:
      - What should I use to slice this loaf of bread?
      - Which tool can cut the tomato into thin slices?
      - What can I spread butter on my toast with?
      - Which utensil has a sharp edge for chopping vegetables?
      - What would I use to cut my steak at dinner?
      - What do I need to cut this sandwich in half?
      - Which utensil slices a cucumber into rounds?
      - What should I use to peel and chop a potato?
    instructions:
      - I need to cut a melon into pieces.
      - Bring me something sharp to chop these onions.
      - Give me the kitchen tool for slicing cheese.
      - Hand me the utensil with a single sharp edge.
      - I want to trim the fat off this meat; pass me the right tool.
      - Give me something to cut the cake into slices.
      - Hand me the sharp kitchen utensil for the vegetables.
      - I want to carve the roast chicken; pass me what cuts it.
  "18/handle":  # knife handle
    questions:
      - "Where should you hold the slicing utensil so you don't get cut?"
      - Which part of the bread-cutting tool is safe to grab?
      - Where do my fingers go on the chopping utensil?
      - Which end of the sharp kitchen utensil should you pass to me?
      - What part of the steak-cutting tool is made for a firm grip?
      - Which part of the slicing utensil should my palm wrap around?
      - Where do you hold the bread-cutting tool so the sharp edge faces away?
      - Which blunt end of the chopping utensil is meant for holding?
    instructions:
      - Pick up the slicing utensil by the end away from the sharp edge.
      - Hand me the bread cutter by its grip so I can take it safely.
      - Hold the chopping tool where my palm would go.
      - Grab the sharp kitchen utensil at its safe end.
      - "Take the cheese slicer by the part that won't cut you."
      - Grip the slicing utensil at its blunt end.
      - Hold the bread-cutting tool where my palm goes, sharp edge down.
      - Pass me the chopping utensil safe end first.
  "18/blade":  # knife blade
    questions:
      - Which part of the kitchen utensil actually cuts the bread?
      - Where is the sharp edge of the slicing tool?
      - Which part of the chopping utensil should never touch my fingers?
      - What part of the steak-cutting tool would I wipe clean after slicing?
      - Which flat metal part of the kitchen cutter goes through the vegetables?
      - Which thin steel part of the slicing utensil does the cutting?
      - What part of the bread-cutting tool would I sharpen?
      - Which part of the chopping utensil goes through the tomato?
    instructions:
      - Carefully pinch the slicing utensil by its flat cutting part.
      - Grab the chopping tool by the sharp metal section.
      - Hold the bread-slicing utensil by the part that does the cutting.
      - Take the kitchen cutter by its thin steel section.
      - Pick up the cheese-cutting utensil by the metal part, not the grip.
      - Pinch the slicing utensil by the flat of its cutting edge.
      - Hold the bread-cutting tool by its steel section, carefully.
      - Grab the chopping utensil by the part that slices.
  "20":  # red screwdriver
    questions:
      - What do I need to tighten this loose screw?
      - Which tool can take the back cover off the remote control?
      - What should I use to assemble this flat-pack shelf by hand?
      - Which tool would pry open the lid of a paint pot?
      - What can turn a slotted screw on the door hinge?
      - What turns the screws that hold the battery lid of the remote shut?
      - Which hand tool would tighten the loose handle on this drawer?
      - What should I use to unscrew the cover of the light switch?
    instructions:
      - I need to loosen the screws on this panel.
      - Bring me the hand tool for turning screws.
      - Hand me something to fix the wobbly cabinet hinge.
      - Give me what I need to open the battery cover of this remote.
      - Pass me the tool with a long metal tip for screws.
      - Tighten the screw on my glasses case with the right tool.
      - Give me the tool for screwing the shelf bracket to the wall by hand.
      - Pass me what I twist to turn screws.
  "20/handle":  # red screwdriver handle
    questions:
      - Where should I hold the screw-turning tool to twist it?
      - Which part of the screw-turning tool gives my palm a grip?
      - What thick part of the tool for screws do you twist by hand?
      - Where should you grab the screw tool so its metal tip points at the screw?
      - Which end of the screw-turning tool is plastic and ridged?
      - Where does my hand twist the screw-turning tool?
      - Which chunky part of the tool for screws fits my palm?
      - What part of the screw tool is the ridged grip?
    instructions:
      - Grab the screw-turning tool by its thick grip.
      - Hold the tool for screws by the part my hand twists.
      - Pick up the screw tool by its ridged plastic end.
      - Take the hinge-fixing tool by the chunky end, not the tip.
      - Hand me the screw-turning tool grip first.
      - Grip the screw-turning tool by its chunky end.
      - Hold the tool for screws where I twist it.
      - Pick up the screw tool by the ridged part, tip pointing down.
  "20/shaft":  # red screwdriver shaft
    questions:
      - Which long metal part of the screw-turning tool goes into the screw head?
      - Where is the thin steel rod of the tool for screws?
      - Which part of the screw tool would you pinch to guide the tip straight?
      - What narrow part connects the grip of the screw-turning tool to its tip?
      - Which part of the hinge-fixing tool is the slender metal rod?
      - Which thin metal part of the screw-turning tool sticks out from the grip?
      - Where is the steel rod of the screw tool that ends in the tip?
      - Which slender part of the tool for screws would you pinch near the screw?
    instructions:
      - Grab the screw-turning tool by its long metal rod.
      - Pinch the tool for screws along its thin steel section.
      - Hold the screw tool by the narrow part near the tip.
      - Take the hinge-fixing tool by the metal rod, not the grip.
      - Pick up the screw-turning tool by its slender steel stem.
      - Pinch the screw-turning tool along its steel rod.
      - Hold the tool for screws by the metal part between grip and tip.
      - Grab the screw tool by its thin rod, close to the tip.
  "21":  # racquetball
    questions:
      - What can I throw for the kids to catch?
      - Which round toy bounces when I drop it?
      - What can I play catch with in the garden?
      - Which small rubber sphere would be fun to bounce against a wall?
      - What should I bring to the court to play a racquet game?
      - What can the dog chase in the garden?
      - Which round toy could I toss to my friend?
      - What bounces high when you throw it at the floor?
    instructions:
      - I want to play catch.
      - Bring me something round that bounces.
      - Hand me the rubber sphere for the game.
      - Give me something to throw against the wall.
      - Pass me the round toy I can roll across the floor.
      - Toss me something round to play catch.
      - Give me the rubber toy that bounces.
      - Bring me the small round toy for the game.
  "22":  # blue cup
    questions:
      - What can I pour cold water into to drink?
      - Which container without a handle is good for a serving of juice?
      - What would you give me to drink some lemonade from?
      - Which simple drinking vessel has no handle at all?
      - What could I fill with ice and soda?
      - What should I drink cold juice from at breakfast?
      - Which light vessel without a loop holds iced water?
      - What would you fill at the tap so I can have a sip of water?
    instructions:
      - "I'm thirsty; bring me something to pour water into."
      - Get me a handleless vessel for my grape juice.
      - Hand me something I can fill with cold milk.
      - Pass me the plain drinking vessel without a handle.
      - I want to share some soda; give me what I can pour it into.
      - Fill something with cold water for me.
      - Bring me the light vessel I drink juice from.
      - Pass me a simple drinking vessel for some iced tea.
  "22/rim":  # blue cup rim
    questions:
      - Which edge of the handleless drinking vessel touches my lips?
      - Where would you pinch the cold-drink container from above?
      - Which circular top edge of the juice vessel should you grip when it is empty?
      - Where does water spill over when the handleless vessel is too full?
      - What part of the plain drinking vessel forms its opening?
      - Which ring at the top of the handleless drinking vessel should you pinch?
      - What edge of the water vessel do my lips press on?
      - Where do you grip the juice container from above when it is empty?
    instructions:
      - Pinch the water vessel at the edge of its opening.
      - Grab the handleless drinking vessel by the ring at its top.
      - Hold the juice container by the edge my lips touch.
      - Take the plastic drinking vessel by its upper edge.
      - Lift the empty water holder from its top border.
      - Pinch the handleless drinking vessel by the ring at its opening.
      - Take the water vessel from above by the edge of its opening.
      - Lift the empty juice container from its upper lip.
  "22/body":  # blue cup body
    questions:
      - Where should you wrap your fingers around the handleless drinking vessel?
      - Which part of the water container holds the liquid?
      - What is the tapered side wall of the juice vessel that I hold while drinking?
      - Where would you grip the cold-drink vessel so nothing spills?
      - Which section of the plain drinking vessel sits below the opening?
      - Which part of the handleless drinking vessel holds my cold water?
      - Where would you wrap a hand around the juice container?
      - Which smooth side of the water vessel do I hold while drinking?
    instructions:
      - Grab the handleless water vessel around its side.
      - Hold the juice container by the wall that holds the liquid.
      - Wrap your gripper around the middle of the cold-drink vessel.
      - Pick up the plastic drinking vessel by its sides, not the top.
      - Take the water holder around its lower section.
      - Grip the handleless drinking vessel around its wall.
      - Hold the juice container by its tapered side.
      - Wrap your fingers around the cold-drink vessel below its opening.
  "36":  # dabao wash soap
    questions:
      - What should I use to wash my hands before dinner?
      - Which bottle helps me get the germs off my hands?
      - What can I lather my hands with after using the bathroom?
      - What should I use to clean my dirty hands after gardening?
      - Which liquid makes bubbles when I scrub my hands?
      - What should I use at the sink after changing the baby?
      - Which bottle helps me scrub my hands clean after cooking raw meat?
      - What foams up when I wash my hands?
    instructions:
      - My hands are dirty; bring me something to wash them.
      - Give me the liquid I use at the sink to clean my hands.
      - Hand me what I need to scrub my hands before cooking.
      - I need to wash the germs off my hands.
      - Pass me the bottle of hand-washing liquid.
      - Bring me something to clean my greasy hands.
      - Hand me the liquid I wash my hands with before eating.
      - I touched something dirty; give me what I need at the sink.
  "36/cap":  # dabao wash soap cap
    questions:
      - What do I open on the hand-washing liquid before using it?
      - Which part closes the hand-washing bottle?
      - What is on top of the bottle I wash my hands with?
      - Which small top keeps the hand-cleaning liquid from leaking?
      - Where would you grab the hand-washing bottle from above?
      - Which part of the hand-washing bottle do I open to refill it?
      - What closes the top of the hand-cleaning liquid?
      - Which small top piece of the bottle I wash my hands with should you grab?
    instructions:
      - Grab the hand-washing bottle by the closure on top.
      - Hold the hand-cleaning liquid by its top.
      - Unscrew the top of the bottle I wash my hands with.
      - Take the hand-washing liquid by the small piece that closes it.
      - Pinch the top of the germ-fighting hand wash.
      - Grab the hand-washing bottle by its small top.
      - Hold the hand-cleaning liquid by its closure, from above.
      - Take the hand-washing bottle by the part you open to refill it.
  "36/body":  # dabao wash soap body
    questions:
      - Which part of the hand-washing bottle holds the liquid?
      - Where do I squeeze the hand-cleaning bottle to get some out?
      - Which section of the bottle I wash my hands with is the widest?
      - Where should you grip the hand-washing liquid to carry it to the sink?
      - Which part of the hand-cleaning bottle is below its top?
      - Which part of the hand-washing bottle do I squeeze at the sink?
      - Where do you hold the hand-cleaning liquid without touching its top?
      - Which main section of the bottle I wash my hands with has the label?
    instructions:
      - Grab the hand-washing bottle around its middle.
      - Hold the hand-cleaning liquid by the part I squeeze.
      - Pick up the bottle I wash my hands with by its side.
      - Take the germ-fighting hand wash by its main section.
      - Wrap your gripper around the container of hand-washing liquid.
      - Grip the hand-washing bottle around its label.
      - Hold the hand-cleaning liquid by the main part, below the top.
      - Lift the hand-washing bottle by its widest section.
  "37":  # nzskincare mouth rinse
    questions:
      - What should I swish around my mouth after brushing?
      - Which liquid kills the germs that cause bad breath?
      - What can I gargle with before my meeting to freshen my breath?
      - Which bottle holds the minty liquid I spit out after swishing?
      - What do I use to rinse my mouth when I cannot brush?
    instructions:
      - I want fresh breath; bring me the liquid I gargle with.
      - Hand me the minty liquid for rinsing my mouth.
      - Give me the bottle I swish from after brushing my teeth.
      - Pass me what I gargle with to kill germs in my mouth.
      - Get me the antiseptic liquid for my mouth.
  "37/cap":  # nzskincare mouth rinse cap
    questions:
      - Which part of the gargling-liquid bottle doubles as a small measure for one dose?
      - What closes the bottle of breath-freshening liquid?
      - Which top of the mouth-swishing liquid should I twist off first?
      - What keeps the minty gargle from spilling out of its bottle?
      - Where would you grab the breath-freshening bottle from the top?
    instructions:
      - Unscrew the top of the gargling liquid for me.
      - Grab the breath-freshening bottle by its screw top.
      - Hold the minty gargle by the piece that closes it.
      - Take the mouth-swishing liquid by the part I pour a dose into.
      - Pinch the top of the bottle I gargle from.
  "37/body":  # nzskincare mouth rinse body
    questions:
      - Which part of the gargling-liquid bottle holds the liquid?
      - Where should you grip the breath-freshening bottle to pour it?
      - Which section of the minty gargle bottle has the label?
      - Where do I hold the mouth-swishing liquid while pouring a dose?
      - Which part of the bottle I gargle from is below the top?
    instructions:
      - Grab the gargling-liquid bottle around its middle.
      - Hold the breath-freshening liquid by its main section.
      - Pick up the minty gargle by the part that holds the liquid.
      - Take the mouth-swishing bottle by its labeled side.
      - Wrap your gripper around the bottle I gargle from.
  "38":  # dabao sod
    questions:
      - What should I rub on my face when my skin feels dry and tight?
      - Which bottle helps keep my hands soft in winter?
      - What can I put on my chapped cheeks after washing my face?
      - Which skin-care bottle do I smooth on after a shower when my skin itches from dryness?
      - What helps my skin stay soft and hydrated all day?
    instructions:
      - My skin is dry; bring me something to soften it.
      - Hand me the skin-softening product for my face.
      - Give me what I rub on my hands when they crack in the cold.
      - Pass me the hydrating skin-care bottle.
      - Get me something to smooth on my dry elbows.
  "38/cap":  # dabao sod cap
    questions:
      - What do I open on the skin-softening bottle before using it?
      - Which part closes the hydrating skin-care bottle?
      - What keeps the skin-softening product from drying out?
      - Which top of the bottle I rub on dry skin should I twist?
      - Where would you grab the hydrating skin-care bottle from above?
    instructions:
      - Open the top of the skin-softening bottle.
      - Grab the hydrating skin-care bottle by its closure.
      - Hold the bottle I rub on dry skin by its top.
      - Take the skin-softening product by the piece that closes it.
      - Pinch the top of the hydrating bottle for my face.
  "38/body":  # dabao sod body
    questions:
      - Which part of the skin-softening bottle holds the product?
      - Where do I squeeze the hydrating skin-care bottle?
      - Which section of the bottle I rub on dry skin has the label?
      - Where should you grip the skin-softening product to carry it?
      - Which part of the hydrating skin-care bottle is below the top?
    instructions:
      - Grab the skin-softening bottle around its middle.
      - Hold the hydrating skin-care bottle by the part I squeeze.
      - Pick up the bottle I rub on dry skin by its side.
      - Take the skin-softening product by its main section.
      - Wrap your gripper around the hydrating bottle for my face.
  "40":  # kispa cleanser
    questions:
      - What can I use to scrub the grease off the kitchen counter?
      - Which bottle helps me get this stain out of my shirt?
      - What should I use to clean the bathroom tiles?
      - Which liquid cuts through the grime on the stove?
      - What can I add to the bucket to mop the floor?
      - What should I use to wipe down the dirty stovetop?
      - Which bottle gets rid of grime in the sink?
      - What can I use to clean the sticky table?
    instructions:
      - I spilled sauce on the counter; bring me something to clean it.
      - Give me the cleaning liquid for the sink.
      - Hand me what I use to remove tough stains.
      - I need something to wash the dirty laundry with.
      - Pass me the bottle of household cleaning liquid.
      - Bring me the household cleaning liquid for the floor.
      - Hand me what I need to clean the greasy oven door.
      - Give me the bottle I clean the kitchen counters with.
  "40/cap":  # kispa cleanser cap
    questions:
      - What do I unscrew before pouring the household cleaning liquid?
      - Which part of the stain-removing bottle keeps children from opening it?
      - What closes the bottle I clean the counters with?
      - Which top piece of the grease-cutting bottle measures a dose?
      - Where would you grab the floor-cleaning liquid from the top?
      - Which part of the household cleaning bottle do I twist to open?
      - What is the child-proof top of the stain remover?
      - What do I fill with one dose of the laundry liquid before pouring?
    instructions:
      - Grab the household cleaning bottle by its screw-on top.
      - Unscrew the closure of the stain remover.
      - Hold the grease-cutting liquid by the piece that closes it.
      - Take the laundry liquid by its top.
      - Pinch the top of the bottle I mop the floor with.
      - Grab the household cleaning bottle by its twist-off top.
      - Hold the stain remover by the child-proof closure.
      - Pinch the top of the laundry liquid bottle.
  "40/body":  # kispa cleanser body
    questions:
      - Which part of the household cleaning bottle holds the liquid?
      - Where should you grip the stain-removing bottle to carry it?
      - Which section of the grease-cutting bottle has the warning label?
      - Where do I squeeze the counter-cleaning bottle?
      - Which part of the laundry liquid bottle is below its top?
      - Which part of the household cleaning bottle do you hold when pouring?
      - Where is the label on the stain remover?
      - Which part of the grease-cutting bottle is below the closure?
    instructions:
      - Grab the household cleaning bottle around its middle.
      - Hold the stain remover by its main section.
      - Pick up the grease-cutting liquid by its side.
      - Take the floor-cleaning bottle by the part that holds the liquid.
      - Wrap your gripper around the bottle of laundry liquid.
      - Grip the household cleaning bottle by its sides to pour.
      - Hold the stain remover around its label.
      - Pick up the laundry liquid by its main section.
  "41":  # darlie toothpaste
    questions:
      - What do I squeeze onto my brush before brushing my teeth?
      - Which soft container do I squeeze to get paste for my brush?
      - Which squeezable dental paste should I pack for a trip?
      - What can I roll up from the end to get the last bit of paste out?
      - Which flat, squeezable container holds minty paste for brushing?
    instructions:
      - I want to brush my teeth; hand me the paste I squeeze.
      - Bring me the squeezable minty paste for my brush.
      - Hand me the soft container of dental paste I squeeze at the sink.
      - Give me the squeeze tube of fluoride paste.
      - Pass me the soft container of fluoride paste.
  "41/cap":  # darlie toothpaste cap
    questions:
      - What do I twist off before squeezing paste onto my brush?
      - Which small part closes the minty dental paste container?
      - What keeps the fluoride paste from drying out at the opening?
      - Which end piece of the squeezable dental paste container do I unscrew?
      - What little piece should I screw back onto the minty paste container after brushing?
      - Which screw-on piece sits at the opening of the minty dental paste container?
      - "What do I put back on the squeezable dental paste so it doesn't dry out?"
      - Which small end piece of the fluoride paste container twists off?
    instructions:
      - Twist off the closure of the minty dental paste so I can brush.
      - Grab the squeezable dental paste container by its screw-on top.
      - Hold the fluoride paste by the little piece at its opening.
      - Take the minty container by the end you unscrew.
      - Pinch the small closure at the top of the teeth-cleaning paste.
      - Grab the minty dental paste by the little screw-on piece.
      - Hold the squeezable dental paste by its closure.
      - Twist off the small top of the fluoride paste for me.
  "41/body":  # darlie toothpaste body
    questions:
      - Which part of the minty dental paste container do I squeeze?
      - Where is the soft, flattened part that holds the fluoride paste?
      - "Which section of the teeth-cleaning container gets rolled up when it's nearly empty?"
      - Where should you grab the squeezable dental paste so nothing comes out?
      - Which long, squishy part of the minty container has the flavor printed on it?
      - Which part of the squeezable dental paste do I press to get paste out?
      - "Where should you hold the minty container so the paste doesn't squirt out?"
      - Which flat, soft part of the fluoride paste container gets rolled up?
    instructions:
      - Grab the squeezable dental paste by its soft middle.
      - Hold the fluoride paste container by the part I squeeze.
      - Pick up the minty teeth-cleaning container by its flat section.
      - Take the dental paste container by the squishy part, gently.
      - Hand me the minty paste by its crimped, rolled-up end.
      - Grip the minty dental paste container by its soft flat part.
      - Hold the squeezable dental paste gently in the middle.
      - Pick up the fluoride paste container by the part I squeeze, without squeezing.
  "43":  # baoke marker
    questions:
      - What can I use to write on the whiteboard?
      - Which thing should I use to label this storage box?
      - What can draw thick lines on a poster?
      - What should I use to sign my name on this package?
      - "Which writing tool leaves bold ink that doesn't wash off easily?"
      - What should I use to write the date on this jar lid?
      - Which writing tool is best for drawing a thick outline on cardboard?
      - What can I color a sign with in bold ink?
    instructions:
      - I need to write a note on the whiteboard.
      - Give me something to draw a big arrow on this poster.
      - Bring me what I can use to label the moving boxes.
      - Hand me a writing tool with thick ink.
      - I want to color in this sign; pass me what draws bold lines.
      - Give me something to write my name on this lunch box.
      - Bring me the thick writing tool for the flip chart.
      - Hand me what I need to mark the cutting line on this board.
  "43/cap":  # baoke marker cap
    questions:
      - What keeps the ink of the whiteboard writer from drying out?
      - Which part of the thick-ink writing tool snaps over its tip?
      - What should I pull off the poster-drawing tool before writing?
      - Which small piece covers the felt point of the labeling tool?
      - What part of the whiteboard writer protects my shirt from ink stains?
      - Which piece of the whiteboard writer do I click back on after writing?
      - What covers the tip of the labeling tool?
      - Which small top of the thick-ink writing tool stops it from staining my bag?
    instructions:
      - Pull off the cover of the whiteboard writer so I can write.
      - Grab the thick-ink writing tool by the piece that covers its tip.
      - Hold the labeling tool by its snap-on top.
      - Take the poster-drawing tool by the little cover at its end.
      - Pinch the top that keeps the whiteboard writer from drying out.
      - Grab the whiteboard writer by the cover on its tip.
      - Hold the labeling tool by the piece I pull off to write.
      - Pinch the little cover of the thick-ink writing tool.
  "43/body":  # baoke marker body
    questions:
      - Where do I hold the whiteboard writer while drawing?
      - Which part of the labeling tool holds the ink?
      - Which barrel-shaped part of the thick-ink writing tool do my fingers wrap around?
      - Where should you grab the poster-drawing tool to hand it over?
      - Which long section of the whiteboard writer is below its cover?
      - Which part of the whiteboard writer do my fingers hold while I write?
      - Where is the long barrel of the labeling tool?
      - Which part of the thick-ink writing tool has the ink inside?
    instructions:
      - Grab the whiteboard writer by its barrel.
      - Hold the labeling tool by the long part that holds the ink.
      - Pick up the thick-ink writing tool by its middle.
      - Take the poster-drawing tool by the part my fingers hold while writing.
      - Hand me the whiteboard writer barrel first, cover pointing up.
      - Grip the whiteboard writer along its barrel.
      - Hold the labeling tool by the long part, not the cover.
      - Pick up the thick-ink writing tool by the section my fingers hold.
  "44":  # hosjam toothpaste pump
    questions:
      - What can I press to get paste for my brush without squeezing anything?
      - Which upright container pushes out dental paste when I press its top?
      - What stands by the sink and gives me a dose of paste for my teeth with one press?
      - Which dental paste container works with one hand and no squeezing?
      - What would a child use to get paste for brushing without the mess of squeezing?
    instructions:
      - Bring me the press-down container of dental paste.
      - Hand me the upright paste for my brush that I push on top.
      - Give me the stand-up dental paste with the press head.
      - I want to brush my teeth without squeezing anything; pass me the right container.
      - Get me the paste container that stands upright by the sink.
  "44/pump":  # hosjam toothpaste pump pump
    questions:
      - Which part of the upright dental paste container do I press down?
      - Where does the paste come out of the stand-up dental paste container?
      - Which spring-loaded head sits on top of the press-down paste container?
      - What part of the upright paste container has the spout?
      - Which piece on top of the stand-up dental paste moves when I push it?
    instructions:
      - Press the head of the upright dental paste for me.
      - Grab the stand-up paste container by its press head.
      - Hold the press-down dental paste by the spout on top.
      - Take the upright paste container by its spring-loaded top.
      - Pinch the head of the stand-up dental paste where the paste comes out.
  "44/body":  # hosjam toothpaste pump body
    questions:
      - Which part of the upright dental paste container holds the paste?
      - "Where should you hold the stand-up paste container so you don't press its head?"
      - Which section of the press-down dental paste is below the spout?
      - Where do I grip the upright paste container while pressing its top?
      - Which tall part of the stand-up dental paste has the label?
    instructions:
      - Grab the upright dental paste container around its middle.
      - Hold the stand-up paste by its tall base, not the head.
      - Pick up the press-down dental paste by the part that holds the paste.
      - Take the upright paste container by its labeled side.
      - Wrap your gripper around the stand-up dental paste below the spout.
  "46":  # dish
    questions:
      - What should I put my sandwich on?
      - What can I serve the cake slices on?
      - Which flat tableware holds my dinner?
      - What should the cookies go on for the guests?
      - Which round flat thing do I eat my pasta from?
      - What should I put the slice of pizza on?
      - Which flat piece of tableware goes under my dinner?
      - What can I set the roast chicken on at the table?
    instructions:
      - Bring me something to put my food on.
      - I want to serve the salad; hand me something flat to put it on.
      - Give me the round tableware for my dinner.
      - Pass me what I eat my breakfast on.
      - Set out the flat ceramic piece for my toast.
      - Give me something flat to serve the cookies on.
      - Bring me the ceramic tableware for my steak.
      - Hand me what I put my dinner on.
  "46/rim":  # dish rim
    questions:
      - Which outer edge of the tableware I eat from can you pinch?
      - Where is the raised border of the flat serving ware?
      - Which part of the dinnerware keeps the sauce from running off?
      - "Where would you hold the round serving ware so you don't touch the food?"
      - Which circular edge of the flat tableware should you grab?
      - Which raised edge of the flat tableware stops food sliding off?
      - Where would you pinch the round serving ware to carry it?
      - Which ring around the dinnerware is farthest from the center?
    instructions:
      - Pinch the flat tableware by its outer edge.
      - Grab the round serving ware at its raised border.
      - Hold the dinnerware by the edge, away from the food.
      - Take the ceramic serving piece by its lip.
      - Lift the tableware I eat from by its circular edge.
      - Take the flat tableware by the ring around its center.
      - Lift the round serving ware by its outer ring.
      - Pinch the dinnerware where the sauce would stop.
  "46/body":  # dish body
    questions:
      - Which part of the flat tableware holds the food?
      - Where is the center of the round serving ware?
      - Which part of the dinnerware do I put my sandwich on?
      - Which flat base of the serving ware does the cake sit on?
      - Where would you support the round tableware from underneath?
      - Which flat middle of the tableware does the food sit on?
      - Where would you slide a gripper under the round serving ware?
      - Which part of the dinnerware is the widest flat area?
    instructions:
      - Grab the flat tableware by its middle.
      - Hold the round serving ware by the part where the food goes.
      - Take the dinnerware by its flat center.
      - Pick up the ceramic serving piece by its base.
      - Support the tableware I eat from under its center.
      - Slide under the flat tableware and lift it by its center.
      - Hold the round serving ware from below its middle.
      - Take the dinnerware by the area where the food lies.
  "48":  # camel
    questions:
      - Which toy animal has a hump on its back?
      - What figure looks like the animal that carries people across the desert?
      - Which toy animal could go a long time without water?
      - Which figurine has a long curved neck and a hump?
      - What little animal figure reminds you of sand dunes and caravans?
    instructions:
      - Bring me the toy animal with a hump.
      - Hand me the figure of the desert animal.
      - Give me the toy of the animal that carries riders through the desert.
      - Pass me the humped animal figure.
      - Get the toy animal with long thin limbs and a hump.
  "48/legs":  # camel legs
    questions:
      - What does the humped toy animal stand on?
      - Which long, thin parts of the desert-animal figure touch the table?
      - Which parts of the humped figurine end in padded feet?
      - What would the desert-animal toy walk across the sand on?
      - Which four parts under the humped toy animal are the thinnest?
    instructions:
      - Grab the humped toy animal by the limbs it stands on.
      - Hold the desert-animal figure by one of its long limbs.
      - Pick up the humped figurine by its thin limbs.
      - Take the desert-animal toy by what it walks on.
      - Pinch the humped toy animal by a limb near its feet.
  "48/head":  # camel head
    questions:
      - Which part of the humped toy animal sits at the end of its long neck?
      - Where are the eyes and mouth of the desert-animal figure?
      - Which end of the humped figurine would chew if it were real?
      - What part of the desert-animal toy is highest at the front?
      - Which part of the humped toy animal has its ears?
    instructions:
      - Grab the humped toy animal by its face.
      - Hold the desert-animal figure by the end of its long neck.
      - Pick up the humped figurine by its snout.
      - Take the desert-animal toy by the part with its ears and eyes.
      - Lift the humped toy animal by the top of its neck.
  "48/body":  # camel body
    questions:
      - Which part of the humped toy animal carries the hump?
      - Where is the torso of the desert-animal figure?
      - What is the largest part of the humped figurine, between its neck and tail?
      - Where would a rider sit on the desert-animal toy?
      - Which part of the humped toy animal do its limbs attach to?
    instructions:
      - Grab the humped toy animal around its middle.
      - Hold the desert-animal figure by its humped back.
      - Pick up the humped figurine by its torso.
      - Grip the humped figure at the saddle spot behind its neck.
      - Wrap your gripper around the belly of the humped toy animal.
  "51":  # elephant
    questions:
      - Which toy animal has big floppy ears and a long nose?
      - What figure looks like the largest land animal?
      - Which animal figure would spray water with its nose?
      - Which toy animal has ivory tusks?
      - What animal figure is famous for never forgetting?
    instructions:
      - Bring me the toy of the biggest land animal.
      - Hand me the figure with huge ears and a long nose.
      - Give me the animal figure that sprays water with its nose.
      - Pass me the grey toy animal with tusks.
      - Get the circus toy animal with the long nose.
  "51/legs":  # elephant legs
    questions:
      - What does the big-eared toy animal stand on?
      - Which four pillar-like parts hold up the long-nosed figure?
      - Which thick parts of the big-eared figurine touch the table?
      - What would the long-nosed toy animal stomp with?
      - Which parts under the big-eared toy animal end in round feet?
    instructions:
      - Grab the big-eared toy animal by one of the pillars it stands on.
      - Hold the long-nosed figure by its thick limbs.
      - Pick up the big-eared figurine by the limbs under its belly.
      - Take the long-nosed toy animal by what it stomps with.
      - Pinch the big-eared toy by a limb near its feet.
  "51/head":  # elephant head
    questions:
      - Which part of the long-nosed toy animal has the big flapping ears?
      - Where are the eyes of the big-eared figurine?
      - Which part of the long-nosed figure do the tusks come out of?
      - What part of the big-eared toy animal sits in front of its torso?
      - Which part of the long-nosed figurine is its face?
    instructions:
      - Grab the long-nosed toy animal by the part with the big ears.
      - Hold the big-eared figurine by its face.
      - Pick up the long-nosed figure by the part where its eyes are.
      - Take the big-eared toy animal by its forehead.
      - Lift the long-nosed figurine by the part the tusks grow from.
  "51/body":  # elephant body
    questions:
      - Which part of the big-eared toy animal is the large round torso?
      - Where is the back of the long-nosed figurine?
      - What is the biggest part of the big-eared figure, between its face and tail?
      - Where would you wrap your hand around the long-nosed toy animal?
      - Which part of the big-eared figurine do the four limbs hold up?
    instructions:
      - Grab the big-eared toy animal around its belly.
      - Hold the long-nosed figurine by its broad back.
      - Pick up the big-eared figure by its torso.
      - Take the long-nosed toy animal around its middle.
      - Lift the big-eared figurine by the part between its face and tail.
  "51/trunk":  # elephant trunk
    questions:
      - Which part of the big-eared toy animal would suck up water?
      - What long, flexible nose hangs from the face of the big-eared figurine?
      - Which part of the big-eared figure would pick up peanuts?
      - What dangles down between the tusks of the big-eared toy animal?
      - Which part of the big-eared figurine would trumpet?
    instructions:
      - Grab the big-eared toy animal by its long nose.
      - Hold the big-eared figurine by the part that sprays water.
      - Pick up the big-eared figure by the nose hanging from its face.
      - Take the big-eared toy animal by what it would grab peanuts with.
      - Pinch the long dangling nose of the big-eared figurine.
  "52":  # rhinoceros
    questions:
      - Which toy animal has a horn on its nose?
      - What figure looks like a heavy, thick-skinned savanna animal with a horn?
      - Which animal figure would charge with a horn on its snout?
      - Which toy animal has armor-like grey skin and a horned nose?
      - Which animal figure has a horn on its snout and short, stumpy limbs?
    instructions:
      - Bring me the toy animal with a horn on its nose.
      - Hand me the figure of the horned, thick-skinned animal.
      - Give me the heavy-looking animal figure with a horned snout.
      - Pass me the armored-looking toy animal with a horn.
      - Get the savanna animal toy that has a horn.
  "52/legs":  # rhinoceros legs
    questions:
      - What does the horn-nosed toy animal stand on?
      - Which short, thick parts of the horned figurine touch the table?
      - Which four stumpy parts hold up the horn-nosed figure?
      - What would the horned toy animal charge on?
      - Which parts under the horn-nosed figurine end in feet?
    instructions:
      - Grab the horn-nosed toy animal by the limbs it stands on.
      - Hold the horned figurine by one of its stumpy limbs.
      - Pick up the horn-nosed figure by the limbs under its belly.
      - Take the horned toy animal by what it charges on.
      - Pinch the horn-nosed figurine by a short limb.
  "52/head":  # rhinoceros head
    questions:
      - Which part of the horned toy animal has its small ears and eyes?
      - Where is the face of the horn-nosed figurine?
      - Which part of the horned figure carries the pointed snout?
      - What part of the horn-nosed toy animal is at its front end?
      - Which part of the horned figurine would it lower before charging?
    instructions:
      - Grab the horned toy animal by its face.
      - Hold the horn-nosed figurine by the part with its ears.
      - Pick up the horned figure by its face, just behind the point.
      - Take the horn-nosed toy animal by the part it lowers to charge.
      - Lift the horned figurine by the part where its eyes are.
  "52/body":  # rhinoceros body
    questions:
      - Which part of the horned toy animal is the heavy, armored-looking torso?
      - Where is the broad back of the horn-nosed figurine?
      - What is the biggest part of the horned figure, between its face and tail?
      - Where would you wrap your hand around the horn-nosed toy animal?
      - Which part of the horned figurine do its four limbs hold up?
    instructions:
      - Grab the horned toy animal around its belly.
      - Hold the horn-nosed figurine by its broad back.
      - Pick up the horned figure by its heavy torso.
      - Take the horn-nosed toy animal around its middle.
      - Lift the horned figurine by the part between its face and tail.
  "52/horn":  # rhinoceros horn
    questions:
      - Which pointed part sticks up from the snout of the thick-skinned toy animal?
      - What would the savanna toy animal charge with?
      - Which sharp tip is on the nose of the armored-looking figure?
      - What part of the thick-skinned toy animal is made of keratin in real life?
      - Which part on the snout of the armored-looking figurine is the most pointed?
    instructions:
      - Grab the thick-skinned toy animal by the point on its nose.
      - Hold the armored-looking figurine by the spike on its snout.
      - Pinch the savanna animal figure by its pointed nose tip.
      - Take the thick-skinned toy animal by what it would charge with.
      - Pick up the armored-looking figurine by the pointy part of its face.
  "57":  # weiquan chicken bouillon
    questions:
      - What can I add to the soup to give it a savory chicken flavor?
      - Which bottle makes my stir-fry taste richer and more savory?
      - What should I sprinkle into the broth to make it taste like chicken stock?
      - Which kitchen bottle adds umami to noodles?
      - What would make this plain rice porridge tastier?
    instructions:
      - My soup is bland; bring me something to make it savory.
      - Hand me the chicken-flavored stock granules.
      - Give me the bottle I shake into the wok for flavor.
      - Pass me what I add to broth for a rich chicken taste.
      - Get me the savory flavor enhancer for the noodles.
  "57/cap":  # weiquan chicken bouillon cap
    questions:
      - What do I open on the chicken-flavor bottle before shaking it?
      - Which part closes the bottle of savory stock granules?
      - What keeps the chicken-flavored granules dry inside their bottle?
      - Which top of the soup-flavoring bottle do I twist off?
      - Where would you grab the savory flavor enhancer from above?
    instructions:
      - Open the top of the chicken-flavor bottle for me.
      - Grab the savory stock granules by the closure on top.
      - Hold the soup-flavoring bottle by its top.
      - Take the chicken-flavored granules by the piece that closes them.
      - Pinch the top of the bottle I shake into the wok.
  "57/body":  # weiquan chicken bouillon body
    questions:
      - Which part of the chicken-flavor bottle holds the granules?
      - Where should you grip the savory stock bottle to shake it?
      - Which section of the soup-flavoring bottle has the label?
      - Where do I hold the chicken-flavored granules while pouring?
      - Which part of the bottle I shake into the wok is below its top?
    instructions:
      - Grab the chicken-flavor bottle around its middle.
      - Hold the savory stock granules by the part that holds them.
      - Pick up the soup-flavoring bottle by its side.
      - Take the bottle I shake into the wok by its main section.
      - Wrap your gripper around the savory flavor enhancer.
  "58":  # darlie toothpaste box
    questions:
      - Which cardboard carton did the new tube of dental paste come in?
      - What rectangular package should I recycle now that the paste tube is out?
      - Which box tells me the flavor and price of my dental paste?
      - What long, thin carton holds a tube of paste for brushing?
      - Which package from the pharmacy still has the paste tube sealed inside?
    instructions:
      - Bring me the carton that the dental paste tube is sold in.
      - Hand me the long cardboard package of paste for brushing.
      - Give me the box the new brushing paste came in so I can recycle it.
      - Pass me the unopened carton of dental paste.
      - Get the thin rectangular box from the bathroom shelf that holds a paste tube.
  "60":  # black mouse
    questions:
      - What do I use to move the cursor on my screen?
      - Which device should I click to open a file on the computer?
      - What do I need to scroll through this web page?
      - Which gadget fits under my palm at the desk and has a scroll wheel?
      - What should I plug into the laptop for easier pointing?
      - What do I move on the desk to control the cursor?
      - Which device has buttons for clicking and a wheel for scrolling?
      - What can I use to drag a file on the computer?
    instructions:
      - I need to click on this icon.
      - Bring me the device that moves the pointer.
      - Hand me the gadget with the scroll wheel.
      - Give me what I use to select text on the computer.
      - Pass me the palm-sized device for my laptop.
      - Bring me the device I point and click with.
      - Give me the computer gadget with a scroll wheel.
      - Hand me the device to move the pointer on my screen.
  "61":  # dabao facewash
    questions:
      - What should I use to wash the oil off my face in the morning?
      - Which tube makes a foamy lather for cleaning my face?
      - What can I use to remove makeup and dirt from my skin before bed?
      - Which product keeps my face from breaking out by cleaning my pores?
      - What do I lather on my cheeks at the sink to wash them?
    instructions:
      - My face feels oily; bring me something to wash it.
      - Hand me the foaming product for my face.
      - Give me what I use to clean my face before bed.
      - Pass me the tube I lather on my face at the sink.
      - Get me something to clear the dirt from my pores.
  "61/cap":  # dabao facewash cap
    questions:
      - What do I open before squeezing out the face-washing foam?
      - Which part closes the tube I wash my face with?
      - What keeps the facial foam from leaking in my bag?
      - Which end of the pore-cleaning tube do I flip open?
      - Where would you grab the face-washing tube by its closure?
    instructions:
      - Open the top of the face-washing tube for me.
      - Grab the facial foam tube by its closure.
      - Hold the tube I wash my face with by its top.
      - Take the pore-cleaning product by the piece that closes it.
      - Pinch the closure of the face-washing foam.
  "61/body":  # dabao facewash body
    questions:
      - Which part of the face-washing tube do I squeeze?
      - Where is the soft part of the facial foam tube that holds the product?
      - Which section of the tube I wash my face with has the label?
      - Where should you grip the pore-cleaning tube to carry it?
      - Which part of the face-washing foam tube is the longest?
    instructions:
      - Grab the face-washing tube around its middle.
      - Hold the facial foam by the part I squeeze.
      - Pick up the tube I wash my face with by its soft section.
      - Take the pore-cleaning product by its main part.
      - Wrap your gripper around the squeezable part of the face-washing tube.
  "62":  # pantene shampoo
    questions:
      - Which hair wash leaves my hair smooth and shiny?
      - What should I use to wash my hair when it feels dry and frizzy?
      - Which bottle in the shower is for glossy, silky hair rather than flakes?
      - What can I lather into my hair to repair damaged ends?
      - Which hair product makes my hair soft and easy to comb?
    instructions:
      - My hair is frizzy; bring me the smoothing hair wash.
      - Hand me the hair wash for shiny, silky hair.
      - Give me the bottle that makes my hair glossy.
      - Pass me the hair-repair wash for my damaged ends.
      - Get me the hair wash that softens my hair.
  "62/cap":  # pantene shampoo cap
    questions:
      - What do I flip open on the smoothing hair wash bottle before using it?
      - Which part closes the smoothing hair wash bottle?
      - What small top keeps the smoothing hair wash bottle from spilling in my bag?
      - Which end of the smoothing hair wash bottle has the flip-top opening?
      - Where should you grab the smoothing hair wash bottle from the top?
    instructions:
      - Grab the smoothing hair wash bottle by its flip-top.
      - Hold the smoothing hair wash bottle by the closure on top.
      - Open the top of the smoothing hair wash bottle for me.
      - Take the smoothing hair wash bottle by the small piece that closes it.
      - Pinch the smoothing hair wash bottle at its snap-shut top.
  "62/body":  # pantene shampoo body
    questions:
      - Which part of the smoothing hair wash bottle holds the liquid?
      - Where should I squeeze the smoothing hair wash bottle to get some out?
      - Which section of the smoothing hair wash bottle has the label?
      - Where do you wrap your hand around the smoothing hair wash bottle to carry it?
      - Which tall main part of the smoothing hair wash bottle is below the top?
    instructions:
      - Grab the smoothing hair wash bottle around its middle.
      - Hold the smoothing hair wash bottle by the part I squeeze.
      - Pick up the smoothing hair wash bottle by its labeled side.
      - Take the smoothing hair wash bottle around its tall main section.
      - Wrap your gripper around the middle of the smoothing hair wash bottle.
  "63":  # head shoulders supreme
    questions:
      - Which premium hair wash keeps dandruff away?
      - What should I use on my itchy, flaky scalp when I want the deluxe formula?
      - Which bottle of anti-dandruff hair wash is the top-of-the-line one?
      - What can stop the white flakes on my collar and still leave my hair silky?
      - Which luxury anti-flake hair wash is in the shower?
    instructions:
      - My scalp is flaky; bring me the premium anti-dandruff hair wash.
      - Hand me the luxury hair wash that fights flakes.
      - Give me the deluxe bottle for my dandruff.
      - Pass me the high-end anti-flake hair cleaner.
      - Get me the premium hair wash that stops itching.
  "63/cap":  # head shoulders supreme cap
    questions:
      - What do I flip open on the premium anti-dandruff bottle before using it?
      - Which part closes the premium anti-dandruff bottle?
      - What small top keeps the premium anti-dandruff bottle from spilling in my bag?
      - Which end of the premium anti-dandruff bottle has the flip-top opening?
      - Where should you grab the premium anti-dandruff bottle from the top?
    instructions:
      - Grab the premium anti-dandruff bottle by its flip-top.
      - Hold the premium anti-dandruff bottle by the closure on top.
      - Open the top of the premium anti-dandruff bottle for me.
      - Take the premium anti-dandruff bottle by the small piece that closes it.
      - Pinch the premium anti-dandruff bottle at its snap-shut top.
  "63/body":  # head shoulders supreme body
    questions:
      - Which part of the premium anti-dandruff bottle holds the liquid?
      - Where should I squeeze the premium anti-dandruff bottle to get some out?
      - Which section of the premium anti-dandruff bottle has the label?
      - Where do you wrap your hand around the premium anti-dandruff bottle to carry it?
      - Which tall main part of the premium anti-dandruff bottle is below the top?
    instructions:
      - Grab the premium anti-dandruff bottle around its middle.
      - Hold the premium anti-dandruff bottle by the part I squeeze.
      - Pick up the premium anti-dandruff bottle by its labeled side.
      - Take the premium anti-dandruff bottle around its tall main section.
      - Wrap your gripper around the middle of the premium anti-dandruff bottle.
  "66":  # head shoulders care
    questions:
      - Which everyday hair wash keeps my scalp healthy and flake-free?
      - What should I use daily for gentle scalp care against dandruff?
      - Which bottle is the everyday-care anti-dandruff hair wash?
      - What can I wash my hair with every day to soothe my scalp?
      - Which mild anti-flake hair wash is meant for daily use?
    instructions:
      - Bring me the everyday anti-dandruff hair wash.
      - Hand me the daily scalp-care hair wash.
      - Give me the gentle hair wash that keeps flakes away.
      - Pass me the bottle for my daily scalp care.
      - Get me the mild anti-flake hair wash I use every day.
  "66/cap":  # head shoulders care cap
    questions:
      - What do I flip open on the everyday scalp-care bottle before using it?
      - Which part closes the everyday scalp-care bottle?
      - What small top keeps the everyday scalp-care bottle from spilling in my bag?
      - Which end of the everyday scalp-care bottle has the flip-top opening?
      - Where should you grab the everyday scalp-care bottle from the top?
    instructions:
      - Grab the everyday scalp-care bottle by its flip-top.
      - Hold the everyday scalp-care bottle by the closure on top.
      - Open the top of the everyday scalp-care bottle for me.
      - Take the everyday scalp-care bottle by the small piece that closes it.
      - Pinch the everyday scalp-care bottle at its snap-shut top.
  "66/body":  # head shoulders care body
    questions:
      - Which part of the everyday scalp-care bottle holds the liquid?
      - Where should I squeeze the everyday scalp-care bottle to get some out?
      - Which section of the everyday scalp-care bottle has the label?
      - Where do you wrap your hand around the everyday scalp-care bottle to carry it?
      - Which tall main part of the everyday scalp-care bottle is below the top?
    instructions:
      - Grab the everyday scalp-care bottle around its middle.
      - Hold the everyday scalp-care bottle by the part I squeeze.
      - Pick up the everyday scalp-care bottle by its labeled side.
      - Take the everyday scalp-care bottle around its tall main section.
      - Wrap your gripper around the middle of the everyday scalp-care bottle.
  "70":  # tape
    questions:
      - What can I use to seal this cardboard package?
      - What should I use to stick this poster on the wall?
      - Which roll can fix a torn page?
      - What can I wrap around the parcel to keep it closed?
      - What sticky roll should I use to wrap the gift?
      - What sticky roll would close this cardboard package?
      - What can I use to hang a drawing on the fridge?
      - What should I use to fix the torn page of this book?
    instructions:
      - I need to seal this package shut.
      - Bring me the sticky roll.
      - Hand me something to stick this note to the door.
      - Give me what I need to mend the ripped paper.
      - Pass me the adhesive roll for the gift wrapping.
      - Bring me the sticky roll for the package.
      - Give me something to stick the poster to the wall.
      - Hand me the roll of sticky strip.

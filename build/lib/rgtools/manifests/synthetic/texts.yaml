# Implicit instructions for the 24 synthetic objects and their parts, written by hand from the catalog
# descriptions (manifests/synthetic/catalog.json) the way the paper's GPT-4 prompt asks for them: per target,
# 5 indirect questions about its function or design and 5 indirect instructions about actions or uses.
# Each text points to one target among the synthetic objects and never names it (validate checks the lexicon).
# Part-level texts name neither the object nor the part. Assembled into instructions.jsonl with:
#   rgtools instructions assemble manifests/synthetic/texts.yaml -o manifests/synthetic/instructions.jsonl
dataset: synthetic
reviewer: rgtools-team
time: "2026-12-13T00:00:00+00:00"
note: hand-written from the catalog descriptions; reviewed
test_fraction: 0.2
targets:
  "0":  # mug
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
      - I'd like a warm drink; hand me what I usually sip it from.
      - Pass me the heavy drinking vessel with a handle on the side.
      - Pour my morning coffee into the right vessel and bring it over.
      - Give me the vessel with a loop on the side for my hot tea.
      - Hand me what I drink steaming cocoa from.
  "0/handle":
    questions:
      - Where should I hold my hot coffee so I don't burn my fingers?
      - Which part of the tea vessel is the loop you slip your fingers through?
      - How would you carry a full, steaming coffee drink without touching the hot sides?
      - What is the safest place to grab the ceramic drinking vessel when it is full of hot tea?
      - Which piece sticks out from the side of the coffee container for my fingers?
      - Which part of the coffee vessel lets me carry it with one finger hooked through?
      - Where would you hold my full tea container to avoid touching the hot wall?
      - What loop on the ceramic drinking vessel should you pinch to lift it?
    instructions:
      - Grab the coffee vessel by the loop on its side so you don't touch the hot ceramic.
      - Pick up my tea by the curved piece meant for fingers.
      - Hold the hot drink container where I would hook my finger.
      - Lift the steaming coffee by the part that stays cool.
      - Take the ceramic drinking vessel by its side loop.
      - Hook your gripper through the loop of the coffee vessel.
      - Grab my tea by the side part that my fingers curl around.
      - Lift the hot drink container by the loop, not the hot wall.
  "0/rim":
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
  "0/body":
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
  "1":  # cup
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
      - I'm thirsty; bring me something to pour water into.
      - Get me a handleless vessel for my apple juice.
      - Hand me something I can fill with cold milk.
      - Pass me the plain drinking vessel without a handle.
      - I want to share some soda; give me what I can pour it into.
      - Fill something with cold water for me.
      - Bring me the light vessel I drink juice from.
      - Pass me a simple drinking vessel for some iced tea.
  "1/rim":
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
  "1/body":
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
  "2":  # knife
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
      - I need to cut an apple into pieces.
      - Bring me something sharp to chop these onions.
      - Give me the kitchen tool for slicing cheese.
      - Hand me the utensil with a single sharp edge.
      - I want to trim the fat off this meat; pass me the right tool.
      - Give me something to cut the cake into slices.
      - Hand me the sharp kitchen utensil for the vegetables.
      - I want to carve the roast chicken; pass me what cuts it.
  "2/handle":
    questions:
      - Where should you hold the slicing utensil so you don't get cut?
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
      - Take the cheese slicer by the part that won't cut you.
      - Grip the slicing utensil at its blunt end.
      - Hold the bread-cutting tool where my palm goes, sharp edge down.
      - Pass me the chopping utensil safe end first.
  "2/blade":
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
  "3":  # scissors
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
  "3/handle":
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
  "3/blade":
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
  "4":  # screwdriver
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
  "4/handle":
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
  "4/shaft":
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
  "5":  # marker
    questions:
      - What can I use to write on the whiteboard?
      - Which thing should I use to label this storage box?
      - What can draw thick lines on a poster?
      - What should I use to sign my name on this package?
      - Which writing tool leaves bold ink that doesn't wash off easily?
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
  "5/cap":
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
  "5/body":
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
  "6":  # toothpaste tube
    questions:
      - What do I squeeze onto my brush before brushing my teeth?
      - What can I use to get my teeth clean and minty?
      - Which soft container holds the minty paste for my brush?
      - What helps freshen my breath when I brush in the morning?
      - What should I pack for cleaning my teeth on a trip?
      - What goes on my brush every night before bed?
      - Which squeezable container fights cavities?
      - What should I take to the bathroom to clean my teeth?
    instructions:
      - I want to brush my teeth.
      - Bring me the minty paste for my brush.
      - Hand me the squeezable thing I use at the bathroom sink every morning.
      - Give me what I put on my brush to fight cavities.
      - Pass me the soft container of fluoride paste.
      - Bring me the minty stuff I squeeze for brushing.
      - I just ate garlic; give me what I brush my teeth with.
      - Hand me the tube-shaped container of dental paste.
  "6/cap":
    questions:
      - What do I twist off before squeezing paste onto my brush?
      - Which small part closes the minty dental paste container?
      - What keeps the fluoride paste from drying out at the opening?
      - Which end piece of the squeezable dental paste container do I unscrew?
      - What little piece should I screw back onto the minty paste container after brushing?
      - Which screw-on piece sits at the opening of the minty dental paste container?
      - What do I put back on the squeezable dental paste so it doesn't dry out?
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
  "6/body":
    questions:
      - Which part of the minty dental paste container do I squeeze?
      - Where is the soft, flattened part that holds the fluoride paste?
      - Which section of the teeth-cleaning container gets rolled up when it's nearly empty?
      - Where should you grab the squeezable dental paste so nothing comes out?
      - Which long, squishy part of the minty container has the flavor printed on it?
      - Which part of the squeezable dental paste do I press to get paste out?
      - Where should you hold the minty container so the paste doesn't squirt out?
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
  "7":  # shampoo bottle
    questions:
      - What should I use to wash my hair in the shower?
      - Which bottle here makes my hair clean and foamy?
      - What do I need to get the oil out of my hair?
      - Which product is for lathering my scalp?
      - What should I bring to the gym for washing my hair after the workout?
      - Which bottle should I take to the shower for washing my hair?
      - What makes a rich lather in my hair?
      - Which product cleans my hair after swimming in the pool?
    instructions:
      - I want to wash my hair.
      - Bring me the hair wash for my shower.
      - Hand me what I lather into my scalp.
      - Give me the bottle of hair cleaning liquid.
      - My hair is greasy; pass me what cleans it.
      - Bring me something to wash the chlorine out of my hair.
      - Hand me the bottle I use on my hair in the shower.
      - Give me the hair-washing liquid.
  "7/cap":
    questions:
      - What do I flip open before pouring hair wash into my palm?
      - Which part closes the hair-washing bottle?
      - What small top keeps the hair cleaning liquid from spilling in my bag?
      - Which end of the hair wash bottle has the flip-top opening?
      - Where should you grab the hair-washing bottle from the top?
      - Which part of the hair-washing bottle snaps shut?
      - What do I open on the hair wash before squeezing some out?
      - Which top piece of the scalp-cleaning bottle should you grab from above?
    instructions:
      - Grab the hair-washing bottle by its flip-top.
      - Hold the hair wash by the closure on top.
      - Open the top of the hair cleaning liquid for me.
      - Take the scalp-washing bottle by the small piece that closes it.
      - Pinch the hair wash bottle at its snap-shut top.
      - Grab the hair-washing bottle by the piece that snaps shut.
      - Hold the hair wash by its flip-open top.
      - Pinch the top of the scalp-cleaning bottle.
  "7/body":
    questions:
      - Which part of the hair-washing bottle holds the liquid?
      - Where should I squeeze the hair wash bottle to get some out?
      - Which section of the scalp-cleaning bottle has the label?
      - Where do you wrap your hand around the hair wash to carry it?
      - Which tall main part of the hair-washing bottle is below the top?
      - Which part of the hair-washing bottle do I squeeze in the shower?
      - Where do you hold the hair wash so you don't open its top?
      - Which wide section of the scalp-cleaning bottle holds the liquid?
    instructions:
      - Grab the hair-washing bottle around its middle.
      - Hold the hair wash by the part I squeeze.
      - Pick up the scalp-cleaning bottle by its labeled side.
      - Take the hair cleaning liquid around its tall main section.
      - Wrap your gripper around the container of hair wash.
      - Grip the hair-washing bottle by its sides.
      - Hold the hair wash by the main part, not the top.
      - Pick up the scalp-cleaning bottle around the part I squeeze.
  "8":  # soap bottle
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
  "8/cap":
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
  "8/body":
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
  "9":  # cleanser bottle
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
  "9/cap":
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
  "9/body":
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
  "10":  # pump bottle
    questions:
      - What should I press to get some lotion for my dry hands?
      - Which bottle dispenses moisturizer when I push down on top?
      - What can I use to soften my dry skin after a shower?
      - Which container lets me get lotion out with one hand?
      - What should I put on my elbows when they feel rough?
      - Which bottle gives a dose of lotion when I push it?
      - What should I put on my hands after the washing-up so they don't dry out?
      - What can I press on to get moisturizer for my legs?
    instructions:
      - My skin is dry; bring me the lotion I press out.
      - Give me the push-down bottle of moisturizer.
      - Hand me what I use to moisturize my hands.
      - I need some body lotion after my shower.
      - Pass me the bottle you press on top to get cream out.
      - Bring me the moisturizer I press out of the bottle.
      - Hand me the lotion for my dry skin.
      - Give me the bottle you push down on to get cream.
  "10/pump":
    questions:
      - Which part of the lotion bottle do I press down to get some out?
      - Where does the moisturizer come out when I push on the bottle?
      - Which spring-loaded top of the moisturizer bottle has a nozzle?
      - What part of the lotion bottle should I lock before traveling?
      - Which piece on top of the cream bottle moves up and down?
      - Which part of the lotion bottle do I push to get a dose?
      - What sits on top of the moisturizer bottle with a spout?
      - Which head of the cream bottle should I press with my palm?
    instructions:
      - Press the top of the lotion bottle to give me some.
      - Grab the moisturizer bottle by its push-down head.
      - Hold the lotion bottle by the nozzle on top.
      - Take the cream bottle by the spring-loaded part.
      - Pinch the head of the moisturizer bottle where the lotion comes out.
      - Push down on the head of the lotion bottle for me.
      - Hold the moisturizer bottle by the part I press.
      - Take the cream bottle by the spout on top.
  "10/body":
    questions:
      - Which part of the lotion bottle holds the cream?
      - Where should you grip the moisturizer bottle so you don't press its top?
      - Which section of the lotion bottle sits below the nozzle?
      - Where do I hold the cream bottle steady while pressing?
      - What part of the moisturizer bottle has the label?
      - Which part of the lotion bottle do you hold steady while I press?
      - Where is the label of the cream bottle?
      - Which part of the moisturizer bottle holds the lotion under the top?
    instructions:
      - Grab the lotion bottle around its middle.
      - Hold the moisturizer bottle by its main section, not the top.
      - Pick up the cream bottle by the part that holds the lotion.
      - Take the lotion bottle by its side.
      - Wrap your gripper around the moisturizer bottle below the nozzle.
      - Grip the lotion bottle around its base.
      - Hold the cream bottle by its side, away from the top.
      - Lift the moisturizer bottle by its lower section.
  "11":  # banana
    questions:
      - What is a good fruit for a quick energy boost before my run?
      - Which long, curved yellow fruit can I peel by hand?
      - What should I add to my smoothie to make it creamy and sweet?
      - Which fruit would a monkey love most?
      - What can I slice onto my breakfast cereal?
      - Which fruit can I eat on the go without washing or cutting it?
      - What yellow fruit turns brown and sweet when it gets very ripe?
      - Which soft fruit would make a good snack for a toddler?
    instructions:
      - I want a sweet yellow fruit to eat.
      - Give me something rich in potassium to snack on.
      - Hand me the curved fruit that I peel before eating.
      - Bring me a fruit to mash into my baby's breakfast.
      - Pass me the long yellow fruit for my smoothie.
      - Give me the fruit I can peel with my hands and eat on a hike.
      - Bring me the sweet fruit for my breakfast oatmeal.
      - Hand me the ripe yellow fruit so I can bake with it.
  "11/stem":
    questions:
      - Which end of the curved yellow fruit do I snap to start peeling it?
      - Where is the tough woody tip of the curved yellow fruit?
      - Which part of the long yellow fruit was attached to the bunch?
      - What narrow end of the curved fruit makes a handy grip?
      - Which part of the peelable yellow fruit should you hold so you don't bruise it?
      - Which hard little end of the curved yellow fruit sticks out at the top?
      - What part of the long yellow fruit do I snap to open the peel?
      - Which tip of the peelable fruit is woody and dry?
    instructions:
      - Hold the curved yellow fruit by the end that was attached to the bunch.
      - Grab the long yellow fruit by its tough narrow tip.
      - Pick up the peelable fruit by the woody end I snap to open it.
      - Take the monkey's favorite fruit by its little top end.
      - Pinch the yellow curved fruit at its stiff end.
      - Take the curved yellow fruit by the dry woody bit at its top.
      - Hold the long yellow fruit by the end I snap to peel it.
      - Pick up the peelable fruit by the hard little top end.
  "11/flesh":
    questions:
      - Which part of the curved yellow fruit do I actually eat?
      - Where is the soft, sweet middle of the long yellow fruit?
      - Which section of the peelable fruit would you grip to avoid its ends?
      - What is the thick curved middle of the yellow fruit?
      - Which part of the yellow fruit gets brown spots as it ripens?
      - Which part of the curved yellow fruit is soft and sweet inside the peel?
      - Where would you hold the long yellow fruit so you don't touch its ends?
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
  "12":  # power drill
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
  "12/handle":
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
  "12/chuck":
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
  "12/battery pack":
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
  "12/body":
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
  "13":  # toy dog
    questions:
      - Which plaything here looks like a pet that barks?
      - Which toy resembles man's best friend?
      - What looks like a little four-legged pet that wags its tail?
      - What could a child who wants a pet that fetches sticks play with?
      - Which figurine here looks like a pet you walk on a leash?
      - Which toy would a child who loves pets that bark want to cuddle?
      - What figure looks like a pet that chases its tail?
      - Which toy here could pretend to guard the house and bark?
    instructions:
      - Bring me the toy that looks like a barking pet.
      - Hand my child the figure of a pet that fetches.
      - Give me the plaything shaped like man's best friend.
      - Pass me the little four-legged pet figure with floppy ears.
      - Get the toy that looks like a pet you take for walks.
      - Give my child the toy that looks like a pet that wags its tail.
      - Bring me the little figure shaped like a pet that loves bones.
      - Hand me the toy pet that would fetch a stick.
  "13/legs":
    questions:
      - What does the barking-pet toy stand on?
      - Which four parts of the fetching-pet figure touch the table?
      - Where are the paws of the toy that looks like man's best friend?
      - What would the toy pet walk on if it were real?
      - Which parts at the bottom of the barking-pet figure are the thinnest?
      - Which thin parts of the barking-pet toy end in paws?
      - What does the fetching-pet figure walk on?
      - Which parts of the toy pet hold it up off the table?
    instructions:
      - Grab the barking-pet toy by the limbs it stands on.
      - Hold the fetching-pet figure by its paws.
      - Pick up the toy pet by the four limbs under its belly.
      - Take the toy of man's best friend by what it walks on.
      - Pinch the pet figurine by one of its limbs.
      - Grab the barking-pet toy by its paws.
      - Hold the toy pet by the limbs that keep it standing.
      - Pinch the fetching-pet figure by a front paw.
  "13/head":
    questions:
      - Where are the floppy ears of the barking-pet toy?
      - Which part of the fetching-pet figure has its nose and eyes?
      - What part of the toy pet would you pat to say good boy?
      - Which end of the man's-best-friend figure has the snout?
      - Which part of the pet figurine would bark if it were real?
      - Which part of the barking-pet toy has the floppy ears and nose?
      - What part of the toy pet would wear a little hat?
      - Which part of the fetching-pet figure would hold a stick in its mouth?
    instructions:
      - Grab the barking-pet toy by its face.
      - Hold the fetching-pet figure by the part with the ears.
      - Pick up the toy pet by its snout.
      - Take the man's-best-friend figurine by the part with its eyes.
      - Lift the pet figurine by its floppy-eared end.
      - Grab the toy pet by its face and ears.
      - Hold the barking-pet toy by the part with its snout.
      - Pick up the fetching-pet figure by the part that would carry a stick.
  "13/body":
    questions:
      - Which part of the barking-pet toy is its belly and back?
      - Where is the middle of the fetching-pet figure, between the limbs?
      - What is the largest part of the toy pet, where the tail attaches?
      - Where would you wrap your hand around the man's-best-friend figure?
      - Which part of the pet figurine connects its face to its tail?
      - Which part of the barking-pet toy would you scratch on its back?
      - Where is the tummy of the fetching-pet figure?
      - Which middle part of the toy pet connects all four limbs?
    instructions:
      - Grab the barking-pet toy around its belly.
      - Hold the fetching-pet figure by its back.
      - Pick up the toy pet by its torso.
      - Take the man's-best-friend figurine around its middle.
      - Lift the pet figurine by the part between its face and tail.
      - Lift the barking-pet toy by the middle of its back.
      - Hold the fetching-pet figure around its tummy.
      - Pick up the toy pet by the part the limbs attach to.
  "14":  # dish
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
  "14/rim":
    questions:
      - Which outer edge of the tableware I eat from can you pinch?
      - Where is the raised border of the flat serving ware?
      - Which part of the dinnerware keeps the sauce from running off?
      - Where would you hold the round serving ware so you don't touch the food?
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
  "14/body":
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
  "15":  # cracker box
    questions:
      - What can I snack on with a slice of cheese?
      - Which cardboard package holds the crunchy baked snacks?
      - What could I put out with a warm bowl of broth for a crunchy side?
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
  "16":  # soup can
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
  "17":  # ball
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
  "18":  # peach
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
  "19":  # pear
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
  "20":  # orange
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
      - Bring me the citrus fruit.
      - Hand me a fruit I can peel and split into segments.
      - Give me something with lots of vitamin C.
      - Pass me the round fruit with a dimpled peel.
      - Bring me a citrus fruit for juice.
      - Give me the round citrus fruit with a dimpled peel.
      - Hand me the fruit I can peel and share in segments.
  "21":  # strawberry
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
  "22":  # tape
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
  "23":  # computer mouse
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

# Implicit instructions for the 64 synthetic objects and their 112 parts, written by hand from the catalog
# descriptions (manifests/synthetic/catalog.json) the way the paper's GPT-4 prompt asks for them: per target,
# 5 indirect questions about its function or design and 5 indirect instructions about actions or uses.
# Each text points to one target among the synthetic objects and never names it (validate checks the lexicon).
# Part-level texts name neither the object nor the part. Objects 0-23 have 8 + 8 texts per target; objects
# 24-63 (added with the 64-object library) have 5 + 5, drafted by an LLM session from the catalog descriptions
# and reviewed with `rgtools instructions validate --strict` and `rgtools instructions merge`.
# Assembled into instructions.jsonl with:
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
      - Get me a handleless vessel for my fruit juice.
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
      - I need to cut a melon into pieces.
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
      - What could I put out with a warm serving of broth for a crunchy side?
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
  "24":  # squat mug
    questions:
      - Which short, wide vessel would hold my cappuccino?
      - What can I warm both hands around while sipping a milky tea?
      - Which stout ceramic vessel with a little loop is best for a big bowlful of hot soup to drink?
      - What should I pour a frothy coffee into if I want it wide and low?
      - Is there a low, chunky drinking vessel with a side loop here?
    instructions:
      - Bring me the short, wide ceramic vessel for my cappuccino.
      - Fetch the chunky drinking vessel that looks like a little tub with a loop.
      - Hand me the broad, low vessel I sip creamy soup from.
      - Give me something wide to hold a frothy milk coffee.
      - Pass me the stubby ceramic drinking vessel.
  "24/handle":
    questions:
      - Where do I hook two fingers to lift the wide cappuccino vessel?
      - Which small loop on the low, chunky drinking vessel stays cool?
      - How should I carry the stout soup vessel without touching its hot wall?
      - What little ring sticks out from the side of the short ceramic vessel?
      - Which piece of the wide coffee vessel is safe to pinch when it is full?
    instructions:
      - Lift the short, wide coffee vessel by its little side loop.
      - Hold the chunky cappuccino vessel where my fingers would hook through.
      - Take the stout soup vessel by the ring on its side.
      - Pick up the low ceramic vessel by the cool loop, not the hot wall.
      - Grip the small ring of the wide drinking vessel.
  "24/rim":
    questions:
      - Which edge of the wide cappuccino vessel touches my lips?
      - Where is the round opening edge of the stout ceramic vessel?
      - What part of the short, wide vessel gets foam on it first?
      - Which circle at the top of the chunky soup vessel do I drink over?
      - Where would lipstick end up on the low coffee vessel?
    instructions:
      - Grab the short, wide vessel by its upper edge.
      - Hold the cappuccino vessel at the round edge where I sip.
      - Pinch the top edge of the stubby ceramic vessel.
      - Take the wide soup vessel by the circle around its opening.
      - Grip the chunky drinking vessel along its lip edge.
  "24/body":
    questions:
      - Which part of the wide cappuccino vessel holds the frothy coffee?
      - Where do I wrap my palms to warm up on the stout soup vessel?
      - What portion of the low ceramic vessel gets hot when it is full?
      - Which round wall of the chunky drinking vessel carries the glaze pattern?
      - Where is the widest part of the short ceramic vessel?
    instructions:
      - Grab the wide cappuccino vessel around its round wall.
      - Hold the stubby soup vessel by its main ceramic wall.
      - Wrap the gripper around the low drinking vessel's side.
      - Take the chunky ceramic vessel by the part that holds the drink.
      - Pick up the wide coffee vessel around its middle.
  "25":  # conical mug
    questions:
      - Which vessel that widens toward the top would suit a layered latte?
      - What should I pour my macchiato into so the layers show?
      - Is there a tall drinking vessel shaped like an upside-down cone with a loop?
      - Which flared ceramic vessel would hold a large milky coffee?
      - What can I serve a tall café latte in here?
    instructions:
      - Bring me the tall flared vessel for my latte.
      - Fetch the coffee vessel that is narrow at the bottom and wide at the top.
      - Hand me the cone-shaped drinking vessel with a loop.
      - Give me the flared ceramic vessel for a layered coffee.
      - Pass me the tapered vessel I use for café lattes.
  "25/handle":
    questions:
      - Where should I hold the flared latte vessel so I don't burn myself?
      - Which loop on the tapered coffee vessel do fingers pass through?
      - How would you lift the cone-shaped drinking vessel when it is full of hot milk?
      - What piece sticks out from the side of the flared ceramic vessel?
      - Which part of the latte vessel is meant for hooking a finger?
    instructions:
      - Lift the flared latte vessel by its side loop.
      - Hold the tapered coffee vessel where the fingers go through.
      - Take the cone-shaped vessel by the loop so you avoid the hot ceramic.
      - Grip the side ring of the wide-topped drinking vessel.
      - Pick up the café latte vessel by the loop on its side.
  "25/rim":
    questions:
      - Which wide edge of the flared latte vessel do my lips touch?
      - Where is the broad opening edge of the cone-shaped coffee vessel?
      - What part of the tapered vessel would the milk foam spill over first?
      - Which circle at the wide end of the latte vessel do I sip from?
      - Where is the flared upper edge of the tall coffee vessel?
    instructions:
      - Grab the tapered latte vessel by its wide upper edge.
      - Hold the cone-shaped vessel at the lip where I drink.
      - Pinch the flared opening edge of the coffee vessel.
      - Take the wide-topped vessel by the circle around its mouth.
      - Grip the edge at the broad end of the latte vessel.
  "25/body":
    questions:
      - Which part of the flared latte vessel holds the layered coffee?
      - Where does the tapered vessel narrow toward its foot?
      - What part of the cone-shaped vessel warms up when hot milk is poured in?
      - Which sloping wall of the latte vessel shows the coffee layers?
      - Where would I wrap my palm around the tall tapered vessel?
    instructions:
      - Grab the flared latte vessel around its sloping wall.
      - Hold the tapered coffee vessel by the part that holds the drink.
      - Take the cone-shaped vessel around its narrow lower half.
      - Pick up the latte vessel by its tapering side.
      - Grip the tall flared vessel around its main wall.
  "26":  # chef knife
    questions:
      - What should I use to chop a big pile of onions quickly?
      - Which heavy, wide-bladed tool would dice these potatoes?
      - What do I need to mince garlic and herbs finely?
      - Which big kitchen cutter can carve the roast chicken?
      - What tool rocks back and forth on the chopping board?
    instructions:
      - Bring me the large wide-bladed cutter for chopping vegetables.
      - Hand me the heavy kitchen tool for mincing herbs.
      - Fetch what I need to slice this pumpkin into chunks.
      - Give me the big sharp utensil for dicing onions.
      - Pass me the tool a cook uses to chop everything on the board.
  "26/handle":
    questions:
      - Where should I hold the heavy chopping tool to stay safe?
      - Which riveted grip of the big kitchen cutter goes in my palm?
      - How do I pass the wide-bladed chopper without cutting anyone?
      - What part of the carving tool should my whole hand wrap around?
      - Which end of the onion chopper is blunt and safe to hold?
    instructions:
      - Hold the big chopping tool by its thick riveted grip.
      - Grab the wide-bladed cutter by the blunt end, away from the edge.
      - Take the heavy kitchen cutter by the part my palm wraps around.
      - Pick up the vegetable chopper by its safe grip.
      - Pass me the carving tool grip first.
  "26/blade":
    questions:
      - Which part of the big chopping tool slices the onions?
      - What wide steel part of the kitchen cutter rocks on the board?
      - Where is the razor-sharp edge of the heavy carving tool?
      - Which part of the vegetable chopper should I wipe clean after cutting garlic?
      - What part of the big cook's tool needs regular sharpening?
    instructions:
      - Carefully grab the wide steel part of the chopping tool near the bolster.
      - Hold the heavy kitchen cutter by its broad cutting part.
      - Pinch the flat of the sharp steel on the carving tool.
      - Take the vegetable chopper by the steel, close to its heel.
      - Grip the wide metal part that does the chopping.
  "27":  # travel mug
    questions:
      - What can I take my hot coffee in on the bus without spilling it?
      - Which insulated container keeps tea hot for hours on a road trip?
      - What fits in the car's drink holder and keeps my drink warm?
      - Which lidded steel vessel should I carry my coffee to work in?
      - What can I toss in my bag full of hot tea without it leaking?
    instructions:
      - Bring me the insulated steel container for my commute coffee.
      - Hand me the lidded drink carrier that fits the car holder.
      - Fetch the vessel that keeps my tea hot all morning.
      - Give me the spill-proof container for my coffee on the go.
      - Pass me the tall insulated flask for the train ride.
  "27/lid":
    questions:
      - Which part of the insulated coffee carrier stops spills?
      - Where is the sip opening on the commute coffee vessel?
      - What do I unscrew to refill the insulated drink container?
      - Which top piece of the steel flask has the little tab?
      - What closes the insulated vessel so it can go in a bag?
    instructions:
      - Grab the insulated coffee carrier by its screw-on top.
      - Hold the steel flask at the spill-proof cover.
      - Take the commute coffee vessel by the piece with the sip opening.
      - Grip the closure on the insulated container.
      - Pick up the steel flask by the part you screw off to refill.
  "27/body":
    questions:
      - Which part of the insulated flask keeps the coffee hot?
      - Where would I put a sticker on the steel commute vessel?
      - What part of the insulated container slides into the car's holder?
      - Which long steel sleeve holds the tea?
      - Where do I hold the commute flask while walking?
    instructions:
      - Grab the insulated flask around its steel sleeve.
      - Hold the commute coffee vessel by its long insulated side.
      - Take the spill-proof container by the part that slides into the car holder.
      - Grip the steel sleeve that holds the hot drink.
      - Pick up the insulated drink carrier around its middle.
  "28":  # wine glass
    questions:
      - What should I pour the red wine into for dinner?
      - Which fragile stemmed vessel do we raise for a toast?
      - What can I serve a chilled white at the table in?
      - Which delicate drinking vessel has a long thin column and a round top?
      - What do sommeliers swirl the drink in to smell it?
    instructions:
      - Bring me the stemmed vessel for the red wine.
      - Hand me the delicate vessel we use for a toast.
      - Fetch the fragile stemmed vessel for the dinner party.
      - Give me something elegant to pour the chardonnay into.
      - Pass me the tall stemmed drinking vessel, gently.
  "28/bowl":
    questions:
      - Which part of the stemmed drinking vessel holds the wine?
      - Where does the wine swirl when I twirl the stemmed vessel?
      - What rounded part of the delicate vessel should I not touch so the wine stays cool?
      - Which fragile rounded part sits on top of the thin column?
      - Where do I pour the red into on the stemmed vessel?
    instructions:
      - Gently grab the stemmed vessel around its rounded top.
      - Hold the delicate vessel by the part that holds the drink.
      - Take the wine vessel by its round upper part, carefully.
      - Grip the fragile round vessel on top of the slender column.
      - Pick up the stemmed vessel around the part you drink from.
  "28/stem":
    questions:
      - Where should I hold the wine vessel so my hand does not warm the wine?
      - Which thin column connects the round top and the foot of the stemmed vessel?
      - What slender part of the delicate vessel do I pinch between my fingers?
      - How do you hold a wine vessel properly at a tasting?
      - Which narrow part of the stemmed vessel is between the foot and the round top?
    instructions:
      - Hold the wine vessel by its slender column.
      - Pinch the thin part between the foot and the round top.
      - Grab the stemmed vessel at its narrow middle.
      - Take the delicate vessel by the column so the wine stays cool.
      - Lift the wine vessel by the thin glass rod under the round top.
  "28/base":
    questions:
      - Which flat round part keeps the stemmed vessel standing?
      - What does the wine vessel rest on at the table?
      - Where is the foot of the delicate stemmed vessel?
      - Which bottom disc of the stemmed vessel touches the tablecloth?
      - What broad part at the bottom stops the tall vessel from tipping?
    instructions:
      - Grab the stemmed vessel by its round foot.
      - Hold the wine vessel at the flat disc it stands on.
      - Take the delicate vessel by its bottom.
      - Pick up the stemmed vessel by the part that sits on the table.
      - Grip the foot of the wine vessel.
  "29":  # frying pan
    questions:
      - What should I fry two eggs in for breakfast?
      - Which shallow cookware can sear this steak on the stove?
      - What do I toss sautéed vegetables in over the flame?
      - Which long-armed metal cookware makes the best pancakes?
      - What do I heat oil in to brown the onions?
    instructions:
      - Bring me the shallow cookware for frying eggs.
      - Hand me what I need to sear the chicken on the stove.
      - Fetch the metal cookware with the long straight arm.
      - Give me something to make pancakes in.
      - Pass me the shallow pan-shaped cookware for the omelette.
  "29/handle":
    questions:
      - Where do I hold the egg-frying cookware to toss the vegetables?
      - Which long straight arm of the shallow cookware stays cooler?
      - How should I lift the hot omelette cookware off the stove?
      - What part of the searing cookware sticks out sideways?
      - Which grip do I hold to slide the pancake onto a plate?
    instructions:
      - Lift the shallow cookware by its long straight arm.
      - Hold the egg-frying cookware by the part that sticks out sideways.
      - Take the hot searing cookware by its grip, never by the hot metal.
      - Grab the long arm of the omelette cookware.
      - Pick up the pancake cookware by the end I tilt it with.
  "29/body":
    questions:
      - Which part of the shallow cookware gets hot on the burner?
      - Where do the eggs sizzle in the frying cookware?
      - What round metal part with low walls holds the oil?
      - Which part of the omelette cookware needs scrubbing after cooking?
      - Where do the sautéed onions go in the shallow cookware?
    instructions:
      - Grab the shallow cookware by its round metal cooking surface, once it has cooled.
      - Hold the frying cookware at its low sloped wall.
      - Take the omelette cookware by the part that sits on the burner.
      - Grip the round cooking surface of the shallow cookware at its edge.
      - Pick up the egg-frying cookware by the part that holds the food.
  "30":  # teapot
    questions:
      - What should I steep loose green leaves in before serving?
      - Which round ceramic vessel with a spout pours the afternoon brew?
      - What do I need to serve tea for four people?
      - Which vessel with a lid and a spout keeps the brew warm on the table?
      - What do I put the tea leaves and boiling water into?
    instructions:
      - Bring me the round vessel with a spout for brewing leaves.
      - Hand me what I use to pour tea for the guests.
      - Fetch the ceramic brewer with a lid and a spout.
      - Give me the vessel to steep the chamomile in.
      - Pass me the pouring vessel for the afternoon brew.
  "30/handle":
    questions:
      - Where should I hold the brewing vessel while pouring?
      - Which curved loop at the back of the tea brewer do I grip?
      - How do I lift the hot brewer full of tea safely?
      - What part opposite the spout is meant for my hand?
      - Which loop of the round brewer stays cool enough to hold?
    instructions:
      - Lift the tea brewer by the loop at its back.
      - Hold the round brewing vessel by the curved grip opposite the spout.
      - Take the hot brewer by the part meant for my hand.
      - Grab the loop of the ceramic brewer to pour.
      - Pick up the tea vessel by its back loop.
  "30/spout":
    questions:
      - Where does the tea come out of the round brewer?
      - Which slanted tube on the front of the brewing vessel pours?
      - What part of the tea vessel might drip after pouring?
      - Which narrow tube points forward on the ceramic brewer?
      - Where should I aim the brewer at the teacup?
    instructions:
      - Grab the tea brewer by the slanted pouring tube.
      - Hold the round brewer at the tube the tea flows out of.
      - Take the brewing vessel by its forward-pointing tube.
      - Pinch the pouring tube of the ceramic brewer.
      - Pick up the tea vessel by the narrow part at the front.
  "30/lid":
    questions:
      - What do I lift off the tea brewer to add more leaves?
      - Which removable cover with a knob sits on top of the round brewer?
      - What keeps the steam inside the brewing vessel?
      - Where is the little knob on the ceramic brewer?
      - Which piece do I hold down while pouring so it doesn't fall off?
    instructions:
      - Grab the removable cover of the tea brewer by its knob.
      - Take the cover off the brewing vessel.
      - Hold the round brewer at the little knob on top.
      - Pinch the small knob of the brewer's cover.
      - Pick up the piece that closes the round tea vessel.
  "30/body":
    questions:
      - Which round belly of the tea brewer holds the hot water?
      - Where do the leaves steep inside the ceramic brewer?
      - What part of the brewing vessel gets too hot to touch?
      - Which part of the tea vessel carries its painted flowers?
      - Where would a tea cosy go on the brewer?
    instructions:
      - Grab the tea brewer around its round belly.
      - Hold the brewing vessel by the part that holds the tea.
      - Take the ceramic brewer around its middle, once it is cool.
      - Grip the belly of the round tea vessel.
      - Pick up the brewer by its main rounded part.
  "31":  # pitcher
    questions:
      - What should I serve lemonade in for the whole table?
      - Which tall vessel with a big loop pours water for everyone?
      - What can I fill with iced tea for the picnic?
      - What do I use to water the houseplants in one go?
      - Which large pouring vessel holds a litre of juice?
    instructions:
      - Bring me the tall pouring vessel for the lemonade.
      - Hand me what I fill with iced water for the table.
      - Fetch the big vessel with the tall loop for the juice.
      - Give me something to water the plants with.
      - Pass me the large vessel for serving drinks to everyone.
  "31/handle":
    questions:
      - Where do I grip the tall pouring vessel with my whole hand?
      - Which tall loop on the lemonade vessel should I hold to pour?
      - How do you carry the full iced-tea vessel without dropping it?
      - What part of the serving vessel is shaped for a whole hand?
      - Which side loop lets me tilt the juice vessel?
    instructions:
      - Lift the tall pouring vessel by its big side loop.
      - Hold the lemonade vessel where the whole hand goes.
      - Take the iced-water vessel by the tall loop to pour.
      - Grab the side loop of the serving vessel.
      - Pick up the juice vessel by the grip on its side.
  "31/body":
    questions:
      - Which part of the tall pouring vessel holds the lemonade?
      - Where do ice cubes float in the serving vessel?
      - What part of the juice vessel fogs up with cold drinks?
      - Which tall wall of the pouring vessel shows how full it is?
      - Where does the water sit in the tall vessel?
    instructions:
      - Grab the tall pouring vessel around its wall.
      - Hold the lemonade vessel by the part that holds the drink.
      - Take the serving vessel around its tall middle.
      - Grip the cold wall of the iced-tea vessel.
      - Pick up the juice vessel around its main part.
  "32":  # bowl
    questions:
      - What should I pour my cereal and milk into?
      - Which deep round vessel holds a serving of hot soup?
      - What can I toss the salad in?
      - Which deep vessel is right for a portion of rice?
      - What do I put the fruit in for the table?
    instructions:
      - Bring me the deep vessel for my cereal.
      - Hand me something deep to serve the soup in.
      - Fetch the round deep vessel for the salad.
      - Give me a deep vessel for the rice.
      - Pass me the deep ceramic vessel for the fruit.
  "32/rim":
    questions:
      - Which round edge of the cereal vessel do I tilt to drink the milk?
      - Where is the upper edge of the deep soup vessel?
      - What part of the salad vessel should I hold when it is full?
      - Which circle at the top of the deep vessel might chip?
      - Where does the soup reach when the deep vessel is too full?
    instructions:
      - Grab the deep cereal vessel by its upper edge.
      - Hold the soup vessel at the round edge of its opening.
      - Pinch the top edge of the deep salad vessel.
      - Take the deep vessel by the circle around its opening.
      - Grip the edge of the deep ceramic vessel.
  "32/body":
    questions:
      - Which deep part of the cereal vessel holds the milk?
      - Where does the soup sit in the deep vessel?
      - What rounded wall of the salad vessel gets warm with hot food?
      - Which part of the deep vessel rests on the table?
      - Where is the deepest point of the ceramic vessel?
    instructions:
      - Grab the deep cereal vessel around its rounded wall.
      - Hold the soup vessel by the part that holds the food.
      - Take the salad vessel by its curved side.
      - Grip the deep ceramic vessel below its edge.
      - Pick up the deep vessel around its sloping wall.
  "33":  # rolling pin
    questions:
      - What do I roll over the dough to flatten the pie crust?
      - Which wooden cylinder makes the pizza base thin?
      - What should I use to roll out cookie dough evenly?
      - Which kitchen tool has a knob at each end and flattens pastry?
      - What can I crush crackers with for a cheesecake base?
    instructions:
      - Bring me the wooden cylinder for flattening dough.
      - Hand me what I need to roll out the pie crust.
      - Fetch the baking tool with a knob at each end.
      - Give me the tool to make the pizza dough thin.
      - Pass me the wooden roller for the cookie dough.
  "33/handle":
    questions:
      - Where do I hold the dough flattener with both hands?
      - Which small knobs at the ends of the wooden cylinder stay still?
      - What do my hands grip when rolling out the pastry?
      - Which parts of the baking tool stick out at each end?
      - Where should I hold the dough tool to keep flour off my palms?
    instructions:
      - Grab the dough flattener by one of its end knobs.
      - Hold the wooden baking tool by a knob at its end.
      - Take the pastry tool by the small grip at one end.
      - Pick up the dough tool by a knob, not the middle.
      - Grip one of the end pieces of the wooden cylinder.
  "33/roller":
    questions:
      - Which thick part of the dough tool touches the pastry?
      - What rolls over the dough when I push the baking tool?
      - Which floured wooden part gets sticky with dough?
      - Where is the widest part of the pastry tool?
      - Which part of the baking tool should I dust with flour first?
    instructions:
      - Grab the dough tool around its thick wooden middle.
      - Hold the pastry tool by the part that rolls on the dough.
      - Take the baking tool by its fat cylinder.
      - Grip the floury middle of the wooden dough tool.
      - Pick up the baking tool around its widest part.
  "34":  # spray bottle
    questions:
      - What can I mist the houseplants with?
      - Which bottle with a squeeze lever sprays cleaner on the window?
      - What should I use to dampen the ironing?
      - Which bottle sends out a fine mist of water?
      - What do I squeeze to spritz the counter with cleaner?
    instructions:
      - Bring me the bottle that mists water on the plants.
      - Hand me the bottle with the squeeze lever for the windows.
      - Fetch the misting bottle for the ironing.
      - Give me what I need to spritz the counter.
      - Pass me the bottle with the pistol-like head.
  "34/trigger":
    questions:
      - Which lever do I squeeze to make the bottle mist?
      - Where does the fine spray come out of the misting bottle?
      - What part on top of the plant misting bottle has the lever and the spray hole?
      - Which head of the window cleaner bottle twists from spray to stream?
      - What part of the misting bottle do my fingers pull?
    instructions:
      - Grab the misting bottle by its squeeze head.
      - Hold the plant misting bottle at the lever on top.
      - Take the window cleaner bottle by the part that sprays.
      - Pinch the head of the misting bottle.
      - Pick up the spritzing bottle by its lever head.
  "34/body":
    questions:
      - Which part of the plant misting bottle holds the water?
      - Where would the cleaner's label be on the misting bottle?
      - What part of the spritzing bottle do I refill?
      - Which plastic part of the misting bottle sits below the lever head?
      - Where do I hold the misting bottle steady while spraying?
    instructions:
      - Grab the plant misting bottle around its plastic bottle.
      - Hold the misting bottle by the part that holds the liquid.
      - Take the window cleaner bottle by its lower part.
      - Grip the refillable part of the spritzing bottle.
      - Pick up the misting bottle around its middle, below the lever.
  "35":  # salt shaker
    questions:
      - What should I sprinkle on the fries?
      - Which little container with holes seasons the soup?
      - What do I shake over my eggs for flavour?
      - Which small dispenser adds saltiness to the salad?
      - What do I need to season the tomatoes at the table?
    instructions:
      - Bring me the little seasoning dispenser with holes.
      - Hand me what I sprinkle on the fries.
      - Fetch the small container for seasoning the soup.
      - Give me something to season my eggs.
      - Pass me the small dispenser from the dinner table.
  "36":  # water bottle
    questions:
      - What should I take to the gym so I don't get thirsty?
      - Which round bottle with a screw top holds drinking water?
      - What can I refill at the fountain on the walk?
      - Which clear plastic container should go in the school bag?
      - What do I drink from on the hike?
    instructions:
      - Bring me a bottle of drinking water.
      - Hand me what I need for a drink on the run.
      - Fetch the bottle I take to the gym.
      - Give me something to quench my thirst on the hike.
      - Pass me the clear bottle with water in it.
  "36/cap":
    questions:
      - What do I twist off to drink from the gym bottle?
      - Which screw top closes the hiking bottle?
      - What part keeps the water from spilling in my bag?
      - Which small round piece sits on the narrow neck of the clear bottle?
      - What should I close after drinking so it doesn't leak?
    instructions:
      - Grab the hiking bottle by its screw top.
      - Hold the gym bottle at the piece on its neck.
      - Take the clear bottle by the part you twist off.
      - Pinch the closure on top of the hiking bottle.
      - Pick up the hiking bottle by its little top.
  "36/body":
    questions:
      - Which part of the hiking bottle holds the water?
      - Where does the label sit on the hiking bottle?
      - What part of the clear bottle do I squeeze when it is empty?
      - Which smooth round part of the gym bottle fits in my hand?
      - Where can I see how much water is left?
    instructions:
      - Grab the hiking bottle around its round middle.
      - Hold the gym bottle by the part that holds the water.
      - Take the hiking bottle around its smooth side.
      - Grip the clear bottle below the neck.
      - Pick up the hiking bottle around its widest part.
  "37":  # beer bottle
    questions:
      - What should I open for a cold drink after work?
      - Which long-necked brown bottle goes in the fridge for the barbecue?
      - What do I need the bottle opener for?
      - Which brown bottle with a crown closure would pair with pizza?
      - What can I offer a guest who wants a lager?
    instructions:
      - Bring me the brown long-necked bottle for the barbecue.
      - Hand me a cold lager.
      - Fetch the brown bottle with the metal crown.
      - Give me something cold to drink with the pizza.
      - Pass me the long-necked bottle from the fridge.
  "37/cap":
    questions:
      - What do I pry off with the opener on the brown bottle?
      - Which crimped metal piece seals the lager bottle?
      - What makes a hiss when the long-necked bottle is opened?
      - Which small metal disc sits on the neck of the brown bottle?
      - What do people collect from opened lager bottles?
    instructions:
      - Grab the brown bottle by its crimped metal crown.
      - Hold the lager bottle at the metal piece on its neck.
      - Pinch the crown of the long-necked bottle.
      - Take the brown bottle by the part the opener pries off.
      - Pick up the lager bottle by its metal seal.
  "37/body":
    questions:
      - Which part of the brown bottle holds the lager?
      - Where does the label go on the long-necked bottle?
      - What part of the brown bottle sweats when cold?
      - Where do I hold the lager bottle to drink?
      - Which wide lower part of the long-necked bottle fits the hand?
    instructions:
      - Grab the brown bottle around its wide lower part.
      - Hold the lager bottle by the glass that holds the drink.
      - Take the long-necked bottle by its neck and shoulders.
      - Grip the cold brown bottle below the neck.
      - Pick up the lager bottle around its middle.
  "38":  # compact drill
    questions:
      - What can drive screws inside this cramped kitchen cabinet?
      - Which short cordless tool fits where the big one does not?
      - What should I use to put up a small shelf in a tight corner?
      - Which light battery tool stands on a big block and drives screws?
      - What do I need to drill a small pilot hole in the cupboard door?
    instructions:
      - Bring me the short cordless tool for the cabinet screws.
      - Hand me the light battery-powered driver for tight spots.
      - Fetch the small tool that drills pilot holes.
      - Give me the stubby cordless tool to assemble the furniture.
      - Pass me the compact battery tool standing on the bench.
  "38/handle":
    questions:
      - Where do I hold the short cordless tool to pull its trigger?
      - Which straight grip of the small battery tool goes in my palm?
      - What part of the stubby driver do my fingers wrap around?
      - Where is the trigger on the compact cordless tool?
      - Which part connects the big block and the motor housing?
    instructions:
      - Hold the short cordless tool by its straight grip.
      - Grab the small battery tool where my hand pulls the trigger.
      - Take the stubby driver by the part between the block and the motor.
      - Grip the compact cordless tool like a pistol.
      - Pick up the small battery tool by its trigger grip.
  "38/chuck":
    questions:
      - Which part of the short cordless tool clamps the bit?
      - Where do I tighten a new drill bit on the small battery tool?
      - What spins at the front of the stubby driver?
      - Which cone-shaped clamp is at the tip of the compact tool?
      - Where does the driver bit go in the short cordless tool?
    instructions:
      - Grab the short cordless tool by the clamp at its front.
      - Hold the small battery tool at the part that grips the bit.
      - Take the stubby driver by its spinning front end.
      - Pinch the cone at the tip of the compact tool.
      - Grip the front clamp of the cordless tool to change the bit.
  "38/battery pack":
    questions:
      - What do I charge overnight for the short cordless tool?
      - Which big block does the small cordless tool stand on?
      - What part do I slide off the stubby driver when it runs flat?
      - Where does the compact tool get its power?
      - Which heavy block at the bottom makes the tool bottom-heavy?
    instructions:
      - Grab the short cordless tool by the block it stands on.
      - Hold the small driver at its rechargeable base block.
      - Take the stubby tool by the power pack at the bottom.
      - Pick up the compact tool by the part I charge.
      - Grip the big block under the grip of the cordless tool.
  "38/body":
    questions:
      - Which short housing above the grip holds the motor?
      - Where is the direction switch on the small cordless tool?
      - What part of the stubby driver sits between the clamp and the grip?
      - Which part of the compact tool hums when it runs?
      - Where are the air vents on the short battery tool?
    instructions:
      - Grab the short cordless tool by its motor housing.
      - Hold the small battery tool at the part above the grip.
      - Take the stubby driver by its upper casing.
      - Grip the motor casing of the compact tool.
      - Pick up the cordless tool by the housing behind the clamp.
  "39":  # hammer
    questions:
      - What do I need to drive this nail into the wall?
      - Which tool with a heavy steel end would hang a picture frame?
      - What should I use to knock the nail in for the shelf bracket?
      - Which striking tool also pulls old nails out?
      - What tool do carpenters swing at nails?
    instructions:
      - Bring me the tool for driving nails.
      - Hand me the heavy steel striker to hang this picture.
      - Fetch what I need to knock this nail in.
      - Give me the tool I swing to fix the fence board.
      - Pass me the nail-driving tool from the toolbox.
  "39/handle":
    questions:
      - Where should I hold the nail-driving tool for a strong swing?
      - Which long part of the striking tool goes in my fist?
      - What part of the carpenter's tool do I grip at its end?
      - Which long grip sticks out from the heavy steel end?
      - How do I pass the nail tool safely to someone?
    instructions:
      - Grab the nail-driving tool by its long grip.
      - Hold the striking tool near the end of its shaft-like grip.
      - Take the carpenter's tool by the part away from the steel.
      - Pick up the nail tool by the long piece I swing with.
      - Grip the nail-driving tool where my fist goes.
  "39/head":
    questions:
      - Which heavy steel end of the nail tool hits the nail?
      - What part of the striking tool has a claw for pulling nails?
      - Where is the flat striking face of the carpenter's tool?
      - Which part of the nail tool makes it heavy?
      - What metal block sits at the end of the striking tool?
    instructions:
      - Grab the nail-driving tool by its heavy steel end.
      - Hold the striking tool at its metal block.
      - Take the carpenter's tool by the part that strikes.
      - Pick up the nail tool by the heavy end.
      - Grip the steel block of the striking tool.
  "40":  # mallet
    questions:
      - What can I tap the floor tiles into place with without cracking them?
      - Which soft-faced striking tool drives tent pegs into the ground?
      - What should I use to knock furniture joints together without dents?
      - Which striking tool has a big round drum of rubber?
      - What do I use to flatten a dented car panel gently?
    instructions:
      - Bring me the soft striking tool for the tent pegs.
      - Hand me the tool with the big rubber drum.
      - Fetch the non-marking striker for the tiles.
      - Give me what I need to tap the chair joint together.
      - Pass me the rubber-faced striking tool.
  "40/handle":
    questions:
      - Where do I hold the rubber-faced striker?
      - Which wooden part of the tent-peg tool slopes down to the table?
      - What part of the soft striking tool do my fingers wrap around?
      - Which long grip of the rubber striker should I swing from?
      - Where would I hold the tile-tapping tool?
    instructions:
      - Grab the rubber-faced striker by its wooden grip.
      - Hold the tent-peg tool by the long piece away from the drum.
      - Take the soft striking tool by its sloping grip.
      - Pick up the tile-tapping tool by the end I swing with.
      - Grip the wooden part of the rubber striker.
  "40/head":
    questions:
      - Which big round part of the soft striker hits the tent peg?
      - What rubber drum of the tile tool strikes without marking?
      - Where is the heavy end of the rubber-faced striker?
      - Which part of the soft striking tool is a fat cylinder?
      - What part of the tent-peg tool bounces off the peg?
    instructions:
      - Grab the soft striker by its rubber drum.
      - Hold the tent-peg tool at its big round end.
      - Take the tile-tapping tool by the part that strikes.
      - Grip the fat rubber cylinder of the striker.
      - Pick up the rubber-faced tool by its heavy end.
  "41":  # pliers
    questions:
      - What can I bend this wire into a hook with?
      - Which pivoted tool grips a tiny nut that my fingers can't turn?
      - What should I use to snip the thin wire?
      - Which tool with two long arms pinches small parts tightly?
      - What do I need to pull the staple out of the board?
    instructions:
      - Bring me the pivoted tool for bending wire.
      - Hand me the gripping tool with two long arms.
      - Fetch what I need to pinch this small nut.
      - Give me the tool that snips thin wire.
      - Pass me the pinching tool from the drawer.
  "41/handle":
    questions:
      - Which two long arms of the wire tool do I squeeze?
      - Where do I hold the pivoted gripping tool?
      - What part of the pinching tool has cushioned grips?
      - Which parts do I press together to close the wire tool?
      - Where does my palm go on the gripping tool?
    instructions:
      - Grab the wire-bending tool by one of its long arms.
      - Hold the pivoted tool at its cushioned grips.
      - Take the pinching tool by the arms I squeeze.
      - Pick up the gripping tool by the long end, away from the tip.
      - Grip the arm of the wire tool.
  "41/jaws":
    questions:
      - Which pointed end of the wire tool pinches the nut?
      - What part of the pivoted tool bends and cuts wire?
      - Where does the tiny part go in the gripping tool?
      - Which short tip of the pinching tool has teeth?
      - What closes when I squeeze the arms of the wire tool?
    instructions:
      - Grab the wire tool by its pointed gripping tip.
      - Hold the pivoted tool at the end that pinches.
      - Take the gripping tool by the short toothed nose.
      - Pinch the tip of the wire tool.
      - Pick up the pinching tool by the part that closes on the wire.
  "42":  # flashlight
    questions:
      - What can I use to see under the sink in the dark?
      - Which handheld light should I grab during a power cut?
      - What do I take camping to find the tent at night?
      - Which battery-powered lamp can I point into the dark cupboard?
      - What helps me look for the keys I dropped behind the sofa?
    instructions:
      - Bring me the handheld light for the power cut.
      - Hand me the battery lamp so I can see under the car.
      - Fetch something to light the path at night.
      - Give me the portable light for the camping trip.
      - Pass me the pocket lamp to check the fuse box.
  "42/head":
    questions:
      - Which wide end of the handheld light shines?
      - Where is the lens of the portable lamp?
      - What part of the camping light should I point at the path?
      - Which end of the battery lamp holds the bulb?
      - What part of the pocket lamp gets warm after a while?
    instructions:
      - Grab the handheld light by its wide shining end.
      - Hold the portable lamp at the end with the lens.
      - Take the battery lamp by its bulb end.
      - Grip the wide front of the camping light.
      - Pick up the pocket lamp by the end that shines.
  "42/body":
    questions:
      - Which long barrel of the handheld light holds the batteries?
      - Where do I hold the portable lamp while walking?
      - What part of the camping light do I unscrew to change the batteries?
      - Which slim part of the battery lamp fits in my fist?
      - Where is the switch on the pocket lamp?
    instructions:
      - Grab the handheld light by its long barrel.
      - Hold the portable lamp where the batteries are.
      - Take the camping light by its slim tube.
      - Grip the battery lamp around its barrel.
      - Pick up the pocket lamp by the part I hold while walking.
  "43":  # glue gun
    questions:
      - What melts sticks of adhesive for my craft project?
      - Which pistol-shaped tool squeezes out hot adhesive?
      - What should I use to stick the felt onto the cardboard?
      - Which electric tool fixes the broken toy with a blob of hot adhesive?
      - What do I plug in to glue the decorations together?
    instructions:
      - Bring me the pistol-shaped tool that melts adhesive sticks.
      - Hand me the hot adhesive tool for the craft project.
      - Fetch what I need to fix this toy with melted adhesive.
      - Give me the electric tool for sticking felt and foam.
      - Pass me the tool that squeezes out hot adhesive.
  "43/handle":
    questions:
      - Where do I hold the hot adhesive tool to press its trigger?
      - Which pistol grip of the craft tool goes in my palm?
      - What part of the melting tool does it stand on?
      - Which grip pushes the adhesive stick forward?
      - Where should I hold the craft tool to avoid the hot tip?
    instructions:
      - Hold the hot adhesive tool by its pistol grip.
      - Grab the craft tool where my finger squeezes.
      - Take the melting tool by the part it stands on.
      - Grip the craft tool below its barrel.
      - Pick up the adhesive tool by the grip, away from the tip.
  "43/nozzle":
    questions:
      - Where does the melted adhesive come out of the craft tool?
      - Which hot metal tip of the pistol-shaped tool can burn me?
      - What part of the melting tool should I clean of strings?
      - Which pointed end of the adhesive tool touches the project?
      - Where is the narrowest part of the pistol-shaped tool?
    instructions:
      - Carefully grab the craft tool by its metal tip, once it is cold.
      - Hold the pistol-shaped tool at the pointed front end.
      - Take the adhesive tool by the tip the melted adhesive comes out of.
      - Pinch the narrow metal end of the melting tool.
      - Pick up the craft tool by its pointed front.
  "43/body":
    questions:
      - Which barrel of the craft tool melts the adhesive stick?
      - Where does the adhesive stick slide in on the pistol-shaped tool?
      - What part of the melting tool sits between the tip and the grip?
      - Which round housing of the craft tool gets warm?
      - Where is the power cord attached to the adhesive tool?
    instructions:
      - Grab the craft tool by its round barrel.
      - Hold the pistol-shaped tool at the part that melts the stick.
      - Take the adhesive tool by its upper housing.
      - Grip the barrel above the pistol grip.
      - Pick up the melting tool by the part between tip and grip.
  "44":  # paintbrush
    questions:
      - What should I dip in the paint to touch up the fence?
      - Which tool with a flat tuft of hairs spreads varnish on the chair?
      - What do I need to paint the window frame?
      - Which tool do artists clean in a jar of water?
      - What can spread the primer evenly on the wall?
    instructions:
      - Bring me the tool with the flat tuft of hairs for painting.
      - Hand me what I need to varnish the chair.
      - Fetch the tool to paint the window frame.
      - Give me something to spread the primer.
      - Pass me the painting tool from the jar.
  "44/handle":
    questions:
      - Where do I hold the painting tool like a pencil?
      - Which long wooden stick of the varnish tool stays clean?
      - What part of the painting tool is away from the wet paint?
      - Which slim part of the fence-painting tool fits my fingers?
      - Where should I hold the artist's tool to paint steady lines?
    instructions:
      - Hold the painting tool by its long wooden stick.
      - Grab the varnish tool by the clean end.
      - Take the painting tool by the part away from the paint.
      - Grip the slim stick of the artist's tool.
      - Pick up the painting tool by its wooden end.
  "44/bristles":
    questions:
      - Which flat tuft of the painting tool soaks up the paint?
      - What part of the varnish tool touches the chair?
      - Where do the hairs of the painting tool spread out?
      - Which part of the artist's tool should I rinse in the jar?
      - What part of the painting tool gets stiff if the paint dries?
    instructions:
      - Grab the painting tool by its flat tuft.
      - Hold the varnish tool at the hairy end.
      - Take the painting tool by the part that holds the paint.
      - Pinch the tuft of the artist's tool.
      - Pick up the painting tool by its flat hairy end.
  "45":  # stubby screwdriver
    questions:
      - What can turn the screw behind the washing machine where there is no room?
      - Which very short tool fits into a cramped space to undo a screw?
      - What should I use on the screw inside this tiny drawer?
      - Which fat little tool turns screws in tight spots?
      - What do I need to tighten the screw under the sink?
    instructions:
      - Bring me the short fat tool for the screw in the tight corner.
      - Hand me the little screw-turning tool that fits anywhere.
      - Fetch the tool that undoes screws in cramped places.
      - Give me the chunky short tool for the screws.
      - Pass me the squat screw tool from the box.
  "45/handle":
    questions:
      - Which fat grip of the short screw tool does my palm turn?
      - Where do I hold the little screw-turning tool?
      - What part of the squat tool has ridges for grip?
      - Which chunky part of the short tool fills my hand?
      - Where should my fingers go on the cramped-space tool?
    instructions:
      - Hold the short screw tool by its fat grip.
      - Grab the little screw-turning tool by the chunky end.
      - Take the squat tool by the part my palm twists.
      - Grip the ridged end of the short tool.
      - Pick up the cramped-space tool by its thick grip.
  "45/shaft":
    questions:
      - Which short steel rod of the squat tool fits into the screw?
      - Where is the metal tip of the short screw tool?
      - What part of the little tool goes into the screw head?
      - Which thin metal part sticks out of the fat grip?
      - What part of the short tool might get magnetic?
    instructions:
      - Grab the short screw tool by its steel rod.
      - Hold the squat tool at the thin metal part.
      - Take the little screw-turning tool by its tip.
      - Pinch the short metal rod of the tool.
      - Pick up the squat tool by the part that goes into the screw.
  "46":  # conditioner bottle
    questions:
      - What do I put on my hair after shampooing to make it soft?
      - Which upside-down bottle in the shower detangles hair?
      - What should I use so my curls are easy to comb?
      - Which squeezable bottle that stands on its lid is for after the hair wash?
      - What smooths frizzy hair in the shower?
    instructions:
      - Bring me the bottle I use after shampooing.
      - Hand me the detangling rinse from the shower.
      - Fetch the upside-down bottle that softens hair.
      - Give me what I need so my hair is easy to comb.
      - Pass me the hair softener bottle that stands on its lid.
  "46/cap":
    questions:
      - Which wide flip closure does the hair softener bottle stand on?
      - What do I flip open to squeeze out the hair softener?
      - Where does the detangling rinse come out of the bottle?
      - Which part at the bottom of the upside-down bottle has a hinge?
      - What keeps the hair softener from dripping in the shower?
    instructions:
      - Grab the hair softener bottle by the flip closure it stands on.
      - Hold the upside-down bottle at its hinged bottom piece.
      - Take the detangling bottle by the closure at the bottom.
      - Pinch the flip-open end of the hair softener bottle.
      - Pick up the upside-down bottle by its wide flip top.
  "46/body":
    questions:
      - Which soft flat part of the hair softener bottle do I squeeze?
      - Where does the label sit on the upside-down shower bottle?
      - What part of the detangling bottle holds the creamy rinse?
      - Which part of the hair softener bottle narrows toward the closure?
      - Where do I hold the upside-down bottle to squeeze?
    instructions:
      - Grab the hair softener bottle around its soft flat part.
      - Hold the upside-down bottle by the part I squeeze.
      - Take the detangling bottle by the part with the label.
      - Grip the shower bottle above its closure.
      - Pick up the hair softener bottle around its middle.
  "47":  # hand cream tube
    questions:
      - What should I rub into my dry, chapped hands?
      - Which small squeezable tube soothes cracked knuckles in winter?
      - What do I put on my hands after washing up?
      - Which little tube standing on its closure moisturises skin?
      - What helps my hands after gardening all day?
    instructions:
      - Bring me the small tube for my dry hands.
      - Hand me the moisturiser tube from the nightstand.
      - Fetch the little tube that soothes chapped skin.
      - Give me something to rub into my cracked knuckles.
      - Pass me the small moisturising tube standing on its closure.
  "47/cap":
    questions:
      - Which small screw closure does the moisturiser tube stand on?
      - What do I unscrew to squeeze out the moisturiser?
      - Where does the cream come out of the little tube?
      - Which part at the bottom of the small tube might get lost?
      - What keeps the moisturiser from drying out?
    instructions:
      - Grab the moisturiser tube by its little screw closure.
      - Hold the small tube at the piece it stands on.
      - Take the skin moisturiser tube by its bottom closure.
      - Pinch the closure of the little moisturiser tube.
      - Pick up the moisturising tube by the part I unscrew.
  "47/body":
    questions:
      - Which soft part of the moisturiser tube do I squeeze?
      - Where is the crimped end of the little tube?
      - What part of the skin moisturiser tube gets flat when it is nearly empty?
      - Which part of the small tube has the printed ingredients?
      - Where do I press to get the last bit of moisturiser out?
    instructions:
      - Grab the moisturiser tube by its soft squeezable part.
      - Hold the little tube at the part that holds the cream.
      - Take the skin moisturiser tube near its crimped end.
      - Grip the soft tube above its closure.
      - Pick up the small tube around its squeezable middle.
  "48":  # mouthwash bottle
    questions:
      - What should I swish in my mouth to freshen my breath?
      - Which minty rinse fights plaque after brushing?
      - What do I gargle with before a date?
      - Which big bathroom bottle has a measuring beaker for a closure?
      - What antiseptic liquid do dentists recommend rinsing with?
    instructions:
      - Bring me the minty rinse for my breath.
      - Hand me the antiseptic liquid I gargle with.
      - Fetch the big bathroom bottle with the measuring closure.
      - Give me something to freshen my breath.
      - Pass me the plaque-fighting rinse.
  "48/cap":
    questions:
      - Which big screw closure of the minty rinse doubles as a measuring beaker?
      - What do I pour a dose of the gargle into?
      - Where is the child-proof closure on the antiseptic bottle?
      - Which part on top of the rinse bottle do I twist off?
      - What keeps the minty liquid from spilling?
    instructions:
      - Grab the minty rinse bottle by its big screw closure.
      - Hold the gargle bottle at the measuring closure.
      - Take the antiseptic bottle by the piece that doubles as a dosing beaker.
      - Pinch the closure on top of the rinse bottle.
      - Pick up the gargle bottle by the part I twist off.
  "48/body":
    questions:
      - Which wide part of the rinse bottle holds the minty liquid?
      - Where do I see how much gargle is left?
      - What part of the antiseptic bottle has the label?
      - Which part of the rinse bottle do I tilt to pour a dose?
      - Where should I hold the big gargle bottle?
    instructions:
      - Grab the minty rinse bottle around its wide middle.
      - Hold the gargle bottle by the part that holds the liquid.
      - Take the antiseptic bottle by its labelled side.
      - Grip the rinse bottle below its closure.
      - Pick up the gargle bottle around its widest part.
  "49":  # toothbrush
    questions:
      - What do I put the minty paste on to clean my teeth?
      - Which small bristled tool should I use before bed?
      - What scrubs plaque off my molars?
      - Which thing should I replace every three months for dental hygiene?
      - What do I use twice a day in front of the bathroom mirror?
    instructions:
      - Bring me what I clean my teeth with.
      - Hand me the small bristled tool from the holder by the sink.
      - Fetch something to scrub my teeth.
      - Give me the dental cleaning tool.
      - Pass me the tool I put the minty paste on.
  "49/handle":
    questions:
      - Which long slim grip of the tooth cleaner do my fingers hold?
      - Where do I hold the dental tool while cleaning my teeth?
      - What part of the tooth scrubber has a rubber grip?
      - Which part of the dental tool stays dry?
      - Where is the end opposite the bristles on the tooth cleaner?
    instructions:
      - Hold the tooth cleaner by its long slim grip.
      - Grab the dental tool at the dry end.
      - Take the tooth scrubber by the part my fingers hold.
      - Grip the slim stick of the dental tool.
      - Pick up the tooth cleaner by the end away from the bristles.
  "49/head":
    questions:
      - Which small end of the tooth cleaner scrubs the teeth?
      - Where do I squeeze the paste on the dental tool?
      - What part of the tooth scrubber wears out first?
      - Which bristled tip should I rinse after cleaning my teeth?
      - What part of the dental tool goes in my mouth?
    instructions:
      - Grab the tooth cleaner by its bristled end.
      - Hold the dental tool at the tip that goes in the mouth.
      - Take the tooth scrubber by its small scrubbing end.
      - Pinch the bristled tip of the dental tool.
      - Pick up the tooth cleaner by the part I put paste on.
  "50":  # hairbrush
    questions:
      - What do I run through my tangled hair in the morning?
      - Which bristled tool smooths hair after drying it?
      - What should I use to detangle my daughter's long hair?
      - Which padded grooming tool has a wide bristled end?
      - What do I use to style my hair before going out?
    instructions:
      - Bring me the grooming tool to detangle my hair.
      - Hand me the wide bristled tool for my hair.
      - Fetch what I need to smooth my hair after the shower.
      - Give me the paddle-shaped tool for combing through knots.
      - Pass me the padded grooming tool from the dresser.
  "50/handle":
    questions:
      - Where do I hold the hair grooming tool while detangling?
      - Which round grip of the paddle-shaped tool fits my palm?
      - What part of the hair tool stays out of the hair?
      - Which long part of the grooming tool do I grab?
      - Where should I hold the hair tool to pass it over?
    instructions:
      - Hold the hair grooming tool by its round grip.
      - Grab the paddle-shaped tool by the part my palm wraps around.
      - Take the hair tool by the long end.
      - Grip the grooming tool away from the bristles.
      - Pick up the hair tool by its grip.
  "50/head":
    questions:
      - Which wide padded end of the grooming tool runs through the hair?
      - Where do the loose hairs collect on the hair tool?
      - What part of the paddle-shaped tool carries the bristles?
      - Which part of the hair tool should I clean of hair?
      - Where is the cushion on the grooming tool?
    instructions:
      - Grab the hair grooming tool by its wide padded end.
      - Hold the paddle-shaped tool at its bristled part.
      - Take the hair tool by the part that touches the hair.
      - Grip the padded end of the grooming tool.
      - Pick up the hair tool by its broad bristled end.
  "51":  # sponge
    questions:
      - What should I use with washing-up liquid to wash the plates?
      - Which absorbent foam block wipes up spilled juice?
      - What has a rough green layer for scrubbing the pot?
      - Which soft squeezable thing cleans the kitchen counter?
      - What do I scrub the burnt frying residue off with?
    instructions:
      - Bring me the foam block for washing up.
      - Hand me something absorbent to wipe up the spill.
      - Fetch the soft scrubbing block from the sink.
      - Give me what I need to clean the counter.
      - Pass me the squishy block with the rough layer.
  "52":  # teddy bear
    questions:
      - What soft toy does my son hug at bedtime?
      - Which stuffed animal with round ears sits on the pillow?
      - What plush toy would comfort a crying toddler?
      - Which cuddly toy should I pack for the sleepover?
      - What soft companion do children cuddle when they are scared?
    instructions:
      - Bring me the cuddly stuffed toy for bedtime.
      - Hand me the soft plush animal with round ears.
      - Fetch the toy my daughter hugs at night.
      - Give me something soft to comfort the baby.
      - Pass me the stuffed animal from the bed.
  "52/head":
    questions:
      - Which round part of the plush toy has the ears and the snout?
      - Where are the button eyes on the cuddly toy?
      - What part of the stuffed animal do children kiss goodnight?
      - Which part of the soft toy has a little nose?
      - Where are the round ears on the plush animal?
    instructions:
      - Grab the plush toy by its round part with the ears.
      - Hold the cuddly animal at the part with the snout.
      - Take the stuffed toy by the part with the face.
      - Pick up the soft toy by the part on top with ears.
      - Grip the stuffed animal's face.
  "52/body":
    questions:
      - Which plump part of the plush toy do children squeeze?
      - Where are the arms and legs attached on the cuddly toy?
      - What part of the stuffed animal holds most of the stuffing?
      - Which round tummy of the soft toy sits on the pillow?
      - Where would a bow tie go on the stuffed animal?
    instructions:
      - Grab the plush toy around its plump tummy.
      - Hold the cuddly animal by its torso.
      - Take the stuffed toy by the part with the arms and legs.
      - Pick up the soft toy around its middle.
      - Grip the round torso of the stuffed animal.
  "53":  # toy car
    questions:
      - What can my son push around the floor making vroom noises?
      - Which little model vehicle rolls across the carpet?
      - What toy with four wheels belongs in the play garage?
      - Which small plastic vehicle would a child race on the track?
      - What do kids roll down the ramp?
    instructions:
      - Bring me the little model vehicle for the play garage.
      - Hand me the plastic vehicle my son races.
      - Fetch the toy that rolls on four wheels.
      - Give me the little vehicle for the race track.
      - Pass me the rolling plastic toy from the floor.
  "53/wheels":
    questions:
      - Which round parts let the little model vehicle roll?
      - What spins under the toy racer when it is pushed?
      - Where are the axles of the plastic racer?
      - Which round black parts of the model vehicle touch the floor?
      - What part of the toy racer might get hair tangled around it?
    instructions:
      - Grab the model vehicle by one of its round rolling parts.
      - Hold the toy racer at the parts that spin.
      - Take the plastic vehicle by the round parts under it.
      - Pinch the rolling parts of the little racer.
      - Pick up the toy racer by the round parts at its side.
  "53/body":
    questions:
      - Which painted part of the model vehicle has the little cabin?
      - Where would a tiny driver sit in the toy racer?
      - What part of the plastic vehicle carries the racing stripes?
      - Which part of the toy racer sits above the axles?
      - Where are the windows of the little model vehicle?
    instructions:
      - Grab the model vehicle by its painted shell.
      - Hold the toy racer at the cabin on top.
      - Take the plastic vehicle by the part above the axles.
      - Grip the shell of the little racer.
      - Pick up the toy racer by its roof and sides.
  "54":  # rubber duck
    questions:
      - What yellow toy floats in the bathtub?
      - Which squeaky bath toy has a little flat beak?
      - What should I give the toddler to play with in the bath?
      - Which small floating bird toy goes in the tub?
      - What squeaks when a child squeezes it at bath time?
    instructions:
      - Bring me the yellow floating bath toy.
      - Hand me the squeaky bird for the bathtub.
      - Fetch the toy that floats at bath time.
      - Give me the little yellow bird toy.
      - Pass me the floating squeaky toy.
  "54/head":
    questions:
      - Which round part of the bath toy has the flat beak?
      - Where are the eyes of the floating yellow toy?
      - What part of the squeaky bird sticks up above the water?
      - Which part of the bath bird do children kiss?
      - Where is the beak on the yellow floating toy?
    instructions:
      - Grab the bath toy by its round part with the beak.
      - Hold the squeaky bird at the part with the eyes.
      - Take the floating toy by the part that sticks up.
      - Pinch the beaked part of the yellow bird.
      - Pick up the bath bird by its upper round part.
  "54/body":
    questions:
      - Which part of the bath toy floats on the water?
      - Where is the little tail of the yellow floating toy?
      - What part of the squeaky bird do children squeeze?
      - Which wide part of the bath bird sits in the water?
      - Where is the squeaker of the floating toy?
    instructions:
      - Grab the bath toy around its floating part.
      - Hold the squeaky bird by the part with the tail.
      - Take the yellow floating toy around its wide bottom.
      - Grip the part of the bath bird I squeeze.
      - Pick up the floating toy around its plump bottom.
  "55":  # toy robot
    questions:
      - Which boxy figure with an antenna can my son pose?
      - What mechanical toy man stands on the shelf?
      - Which little plastic android should go in the toy box?
      - What toy has a square face and an antenna?
      - Which figure walks stiffly in science-fiction games?
    instructions:
      - Bring me the boxy toy figure with the antenna.
      - Hand me the little mechanical man.
      - Fetch the square-faced figure from the shelf.
      - Give me the plastic android for the game.
      - Pass me the boxy toy with the antenna.
  "55/head":
    questions:
      - Which square part of the mechanical figure has the antenna?
      - Where are the light-up eyes of the boxy toy?
      - What part of the plastic android sits on its shoulders?
      - Which cube on top of the toy figure might turn around?
      - Where is the antenna of the mechanical toy?
    instructions:
      - Grab the mechanical figure by its square part with the antenna.
      - Hold the boxy toy at the cube on its shoulders.
      - Take the plastic android by the part with the eyes.
      - Pinch the square face of the toy figure.
      - Pick up the mechanical toy by its upper cube.
  "55/body":
    questions:
      - Which boxy torso of the mechanical figure holds the batteries?
      - Where are the arms attached on the plastic android?
      - What part of the toy figure stands on two legs?
      - Which chest of the mechanical toy has the control panel?
      - Where is the widest part of the boxy figure?
    instructions:
      - Grab the mechanical figure around its boxy torso.
      - Hold the plastic android by its chest.
      - Take the toy figure by the part with the arms and legs.
      - Grip the torso of the boxy toy.
      - Pick up the mechanical toy around its middle.
  "56":  # stapler
    questions:
      - What can I fasten these printed pages together with?
      - Which desk tool drives a metal clip through a stack of paper?
      - What should I use to attach the receipt to the form?
      - Which office gadget do I press down to bind a report?
      - What do I need to pin the flyer sheets together?
    instructions:
      - Bring me the desk tool that fastens papers together.
      - Hand me what I press to bind these pages.
      - Fetch the office gadget that punches metal clips through paper.
      - Give me the tool to attach the receipt to the invoice.
      - Pass me the paper-fastening tool from the desk.
  "56/top":
    questions:
      - Which upper lever of the paper fastener do I press down?
      - Where are the metal clips loaded in the desk fastener?
      - What part of the paper-binding tool does my palm push?
      - Which hinged piece of the desk gadget swings open for refills?
      - What part of the paper fastener pushes the clip through?
    instructions:
      - Grab the paper fastener by its upper lever.
      - Hold the desk gadget at the part I press down.
      - Take the paper-binding tool by the hinged lever above the plate.
      - Grip the piece of the fastener that holds the clips.
      - Pick up the desk fastener by its pressing lever.
  "56/base":
    questions:
      - Which flat plate of the paper fastener does the paper rest on?
      - What part of the desk gadget bends the clip's legs?
      - Where is the anvil of the paper-binding tool?
      - Which bottom plate of the fastener touches the desk?
      - What part keeps the paper fastener steady on the table?
    instructions:
      - Grab the paper fastener by its flat bottom plate.
      - Hold the desk gadget at the plate the paper lies on.
      - Take the paper-binding tool by the part that rests on the desk.
      - Pinch the front of the flat plate of the fastener.
      - Pick up the desk fastener by its bottom.
  "57":  # alarm clock
    questions:
      - What will wake me up at six tomorrow morning?
      - Which round bedside device rings loudly at the set time?
      - What do I set before going to sleep so I'm not late?
      - Which twin-belled gadget ticks on the nightstand?
      - What tells the time and rings to get me out of bed?
    instructions:
      - Bring me the device that wakes me up in the morning.
      - Hand me the round ringing timepiece from the nightstand.
      - Fetch what I set before going to sleep.
      - Give me the ticking timepiece with two domes on top.
      - Pass me the bedside timepiece that rings.
  "57/bells":
    questions:
      - Which metal domes on the bedside timepiece ring?
      - What part of the wake-up device makes the loud noise?
      - Where does the little striker hit on the ringing timepiece?
      - Which two shiny domes sit on top of the round timepiece?
      - What part should I muffle so the ringing is quieter?
    instructions:
      - Grab the ringing timepiece by one of its metal domes.
      - Hold the wake-up device at the domes on top.
      - Take the bedside timepiece by the part that rings.
      - Pinch a shiny dome of the round timepiece.
      - Pick up the wake-up device by its ringing domes.
  "57/body":
    questions:
      - Which round face of the wake-up device shows the time?
      - Where are the hands of the bedside timepiece?
      - What part of the ringing device stands on little feet?
      - Which part holds the ticking mechanism?
      - Where do I read the hour on the round timepiece?
    instructions:
      - Grab the wake-up device around its round face.
      - Hold the bedside timepiece by the part that shows the time.
      - Take the ringing device by its round case.
      - Grip the case that stands on little feet.
      - Pick up the round timepiece by its face, not the domes.
  "58":  # game controller
    questions:
      - What do I hold in both hands to play the video game?
      - Which handheld device has thumbsticks and buttons?
      - What should I pass my friend so she can play too?
      - Which gadget do I need to steer the car in the console game?
      - What vibrates in my hands when the game character gets hit?
    instructions:
      - Bring me the handheld device for the video game.
      - Hand me the thing with the thumbsticks.
      - Fetch the two-handed gadget for the console.
      - Give me what I need to play the racing game.
      - Pass me the device with the buttons for player two.
  "59":  # apple
    questions:
      - Which crisp red fruit should I pack in the lunchbox?
      - What fruit keeps the doctor away if eaten every day?
      - What can I slice for a pie with cinnamon?
      - Which shiny round fruit crunches when bitten?
      - What should I press for fresh cider?
    instructions:
      - Bring me the crisp shiny fruit for my lunch.
      - Hand me a round crunchy fruit.
      - Fetch the fruit I bake into a pie with cinnamon.
      - Give me something crunchy and sweet to eat.
      - Pass me the red fruit from the fruit basket.
  "59/stem":
    questions:
      - Which short woody stalk sticks out of the crisp fruit?
      - What do I twist until it snaps to find the initial of my crush?
      - Where did the crunchy fruit hang from the tree?
      - Which little brown twig is on top of the red fruit?
      - What part of the crisp fruit should I not eat?
    instructions:
      - Grab the crisp fruit by its little woody stalk.
      - Pinch the twig on top of the red fruit.
      - Hold the crunchy fruit by the stalk it hung from.
      - Take the shiny fruit by its short brown stalk.
      - Pick up the crisp fruit by the twig on top.
  "59/body":
    questions:
      - Which part of the crisp fruit do I bite into?
      - Where is the shiny skin of the red fruit?
      - What part of the crunchy fruit do I slice for the pie?
      - Which round part of the fruit holds the juicy white flesh?
      - Where would I polish the red fruit on my shirt?
    instructions:
      - Grab the crisp fruit around its round flesh.
      - Hold the red fruit by its shiny skin.
      - Take the crunchy fruit around its middle.
      - Grip the juicy round part of the fruit.
      - Pick up the shiny fruit by the part I bite.
  "60":  # carrot
    questions:
      - Which root vegetable should I give the rabbit?
      - What root can I grate into the salad?
      - Which crunchy vegetable snack is good for the eyes?
      - What vegetable goes in the stew with the potatoes?
      - What do children use as a snowman's nose?
    instructions:
      - Bring me the long tapering vegetable.
      - Hand me the root for the rabbit.
      - Fetch the root vegetable for the soup.
      - Give me a crunchy vegetable snack.
      - Pass me the vegetable for the snowman's nose.
  "60/leaves":
    questions:
      - Which leafy green tuft sits on the root vegetable?
      - What part of the root vegetable do I cut off and compost?
      - Where would the rabbit nibble first on the root vegetable?
      - Which feathery green part was above the soil?
      - What green part of the root vegetable can go into pesto?
    instructions:
      - Grab the root vegetable by its leafy green tuft.
      - Hold the snowman-nose vegetable at its green top.
      - Take the root vegetable by the feathery part that grew above ground.
      - Pull the root vegetable by its green sprigs.
      - Pick up the root vegetable by its frondy end.
  "60/root":
    questions:
      - Which long tapering part of the vegetable do I eat?
      - What part of the rabbit's favourite vegetable do I peel?
      - Where does the crunchy vegetable taper to a point?
      - Which part grew under the soil?
      - What part of the crunchy vegetable do I grate into the salad?
    instructions:
      - Grab the crunchy vegetable by its long tapering part.
      - Hold the snowman-nose vegetable by the part I eat.
      - Take the crunchy vegetable by the part that grew underground.
      - Grip the thick crunchy part below the green tuft.
      - Pick up the rabbit's vegetable by its crunchy tapering part.
  "61":  # mustard bottle
    questions:
      - What tangy yellow sauce should I squirt on my hot dog?
      - Which squeezable yellow bottle goes with burgers at the barbecue?
      - What should I add to the ham sandwich for some tang?
      - Which condiment bottle is bright yellow with a pointed tip?
      - What do I need for the honey dressing besides honey?
    instructions:
      - Bring me the tangy yellow sauce for the hot dogs.
      - Hand me the yellow condiment bottle.
      - Fetch the squeezable sauce for the burgers.
      - Give me something tangy for the sandwich.
      - Pass me the bright yellow squeeze bottle from the fridge.
  "61/cap":
    questions:
      - Which pointed tip of the yellow condiment bottle squirts the sauce?
      - What do I open before squeezing the tangy sauce?
      - Where does the hot-dog sauce come out?
      - Which part of the yellow bottle gets crusty with dried sauce?
      - What part on top of the condiment bottle do I twist to open?
    instructions:
      - Grab the yellow condiment bottle by its pointed tip.
      - Hold the tangy sauce bottle at the part I twist open.
      - Take the hot-dog sauce by the dispensing tip.
      - Pinch the pointed closure of the yellow bottle.
      - Pick up the condiment bottle by the part on top.
  "61/body":
    questions:
      - Which yellow part of the condiment bottle do I squeeze?
      - Where does the label sit on the tangy sauce bottle?
      - What part of the yellow bottle holds the sauce?
      - Which soft part of the hot-dog sauce bottle dents when squeezed?
      - Where do I hold the yellow bottle to squirt the sauce?
    instructions:
      - Grab the yellow condiment bottle around its squeezable part.
      - Hold the tangy sauce bottle by the part that holds the sauce.
      - Take the hot-dog sauce bottle by its labelled side.
      - Grip the yellow bottle below its tip.
      - Pick up the condiment bottle around its middle.
  "62":  # chips can
    questions:
      - Which tall tube of stacked crisps should we open for the party?
      - What salty snack comes in a cardboard cylinder?
      - What should I bring for the road trip to munch on?
      - Which snack tube has a plastic lid that seals it again?
      - Where are the stacked potato snacks?
    instructions:
      - Bring me the tall tube of stacked potato snacks.
      - Hand me the salty snack in the cardboard cylinder.
      - Fetch something to munch on during the film.
      - Give me the snack tube with the plastic lid.
      - Pass me the cylinder of crunchy potato slices.
  "63":  # lemon
    questions:
      - What can I squeeze over the grilled fish?
      - Which sour yellow fruit goes into lemonade?
      - What should I slice for my tea?
      - Which citrus fruit is oval and bright yellow?
      - What can I zest for the cake?
    instructions:
      - Bring me the sour yellow fruit.
      - Hand me the citrus fruit to squeeze over the fish.
      - Fetch something sour to slice for the tea.
      - Give me the oval yellow citrus.
      - Pass me the fruit I need for the lemonade.

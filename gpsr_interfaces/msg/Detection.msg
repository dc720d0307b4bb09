# One thing perception saw in a camera frame (an object or a person).
string name              # canonical name (lower case, underscores); "" for an unrecognised person
string kind              # "object" or "person"
string category          # object category ("drinks"), "" for people
float64 x                # position in the map frame, metres
float64 y
float64 z
string location          # the placement it stands on, "" if none or a person
string room              # the room it is in
string gesture           # a person's gesture ("waving", "pointing left"), "" if none
bool face_visible        # people: the face was in view, so the name is recognised
uint32 pixel_count       # how many pixels of the segmentation mask it covered
float32 confidence       # 0..1

# One thing perception saw in a camera frame (an object or a person).
string name              # canonical name (lower case, underscores); "" for an unrecognised person
string kind              # "object" or "person"
string category          # object category ("drinks"), "" for people
float64 x                # position in the map frame, metres
float64 y
float64 z
string location          # the placement it stands on, "" if none or a person
string room              # the room it is in
string gesture           # a person's gesture ("waving", "pointing left"), "" if none or not judged
string posture           # a person's posture judged from the image: "standing", "sitting", "lying"; "" if not judged
string colour            # the colour of a person's top garment ("red"), "" if not judged
string garment           # a person's top garment ("t_shirt", "jacket"), "" if not judged
bool from_front          # people: the face side was in view (front-only cues of clothes could be seen)
bool face_visible        # people: the face was in view, so the name is recognised
uint32 pixel_count       # how many pixels of the segmentation mask it covered
float32 confidence       # 0..1

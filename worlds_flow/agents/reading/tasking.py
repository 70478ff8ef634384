"""Tasking orders read as the description they stand for. Operators of search-and-rescue and
inspection flights write field labels ("TASK:", "AREA:", "TARGET:", "LAST SEEN:") and the
short forms of their trade ("bldg", "approx", "rbt", "R. Cam", "S of", "2x cars"). A label
names a field, never an object of the map: the TARGET field states the sought object, AREA and
LAST SEEN say where it is (the target lies inside each area), TASK only says what to do, and a
closing instruction ("Report loose stonework.", "Check both banks.") locates nothing."""

from __future__ import annotations

import re

from worlds_flow.agents.reading.measured_ways import measured_ways
from worlds_flow.agents.reading.modifiers import COMPASS
from worlds_flow.agents.reading.words import colour_of, object_word

# Field labels by what their value is. Labels the form reader already knows ("Target:",
# "Location:", "Colour:") stay its own; these are the tasking order's.
_ORDER_LABELS = ("task", "tasking", "job", "mission", "objective", "request")
_SOUGHT_LABELS = ("target", "object", "subject")
_AREA_LABELS = ("area", "search area", "sector", "zone", "vicinity", "area of search")
_SEEN_LABELS = ("last seen", "last known position", "last known location", "last known", "lkp",
                "lkl", "last position")
_LABELS = sorted((*_ORDER_LABELS, *_SOUGHT_LABELS, *_AREA_LABELS, *_SEEN_LABELS), key=len,
                 reverse=True)
# A label at a sentence start, then its colon
_FIELD = re.compile(r"(?:^|(?<=[.!?;]\s)|(?<=[.!?;]))\s*(" + "|".join(
    re.escape(x).replace(r"\ ", r"\s+") for x in _LABELS) + r")\s*:\s*", re.I)
# A part of an area that is a grid's label, not a place ("sector 4", "grid ref SP 123 456")
_GRID_PART = re.compile(r"^(?:sector|zone|grid(?:\s+ref)?|box|square|quadrant|search box|"
                        r"segment)\s+[\w\s-]{1,12}$", re.I)
# Instructions that close an order: what to do or report there, no locator
_INSTRUCTION = re.compile(r"^(?:x\s?\d+|\d+\s?x)?\s*(?:passes?\s*,\s*)?(?:check|report|confirm|"
                          r"advise|photograph|record|note|film|look for damage|assess|"
                          r"identify|count)\b", re.I)
# "reg ends 4KD", "reg. AB12 CDE", "VRM AB12CDE": a vehicle's registration, no map object
_REGISTRATION = re.compile(r",?\s*\b(?:reg(?:istration)?\.?|vrm|plate)\s+(?:(?:no\.?|number|"
                           r"ends|ending|starts|starting|begins)\s+(?:in\s+|with\s+)?)?"
                           r"[A-Z0-9]{2,8}(?:\s[A-Z0-9]{3})?\b", re.I)


def _fields(text: str) -> list[tuple[str, str]] | None:
    """(label, value) of each field, or None when the text is no tasking order: it needs an
    order, area or last-seen label (a form with only "Target:" is the form reader's)."""
    marks = list(_FIELD.finditer(text))
    if not marks:
        return None
    labels = [re.sub(r"\s+", " ", m.group(1).lower()) for m in marks]
    if not any(lb in _ORDER_LABELS or lb in _AREA_LABELS or lb in _SEEN_LABELS for lb in labels):
        return None
    out: list[tuple[str, str]] = []
    if text[:marks[0].start()].strip():
        out.append(("", text[:marks[0].start()].strip()))
    for m, label, nxt in zip(marks, labels, [*marks[1:], None], strict=True):
        value = text[m.end():nxt.start() if nxt is not None else len(text)].strip()
        out.append((label, value if value.endswith((".", "!", "?")) else value + "."))
    return out


def _areas(value: str) -> list[str]:
    """The sentences an AREA field stands for: the target inside each place it lists; "A to
    B" is between them; "A between B and C" is inside A and between B and C."""
    out = []
    for part in (p.strip() for p in value.split(",")):
        if not part or _GRID_PART.match(part):
            continue
        to = re.fullmatch(r"(.+?)\s+to\s+(.+)", part)
        if to is not None:
            out.append(f"It is between {to.group(1)} and {to.group(2)}.")
            continue
        within, _, between = part.partition(" between ")
        if re.match(r"(?:in|inside|within|on|at|near|by|along|around|between)\b", within,
                    re.I):
            out.append(f"It is {within}.")
        elif within:  # the article keeps a name's own "and" inside it ("the Rose and Crown")
            the = "" if re.match(r"(?:the|a|an)\b", within, re.I) else "the "
            out.append(f"It is in {the}{within}.")
        if between:
            out.append(f"It is between {between}.")
    return out


def trade_words(text: str) -> str:
    """The short forms of the operators' trade written out ("bldg", "approx 3 storey", "poss.",
    "w/", "rbt", "jct", "R. Cam", "2x cars", "N-bound"). A hedge on a measure states it still
    ("approx 3 storey" is three storeys); a distance before a side is no count ("300m S of X" is
    south of X)."""
    t = re.sub(r"\b([Bb])ldg(s?)\b\.?", lambda m: ("B" if m.group(1) == "B" else "b") + "uilding"
               + m.group(2), text)
    t = re.sub(r"\b(?:approx|approximately|appr|ca|circa)\b\.?\s*(?=\d)", "", t, flags=re.I)
    t = re.sub(r"\bposs\.?(?=\s)", "possibly", t, flags=re.I)
    t = re.sub(r"(?<!\w)w/o(?=\s)", "without", t, flags=re.I)
    t = re.sub(r"(?<!\w)w/(?=\s)", "with", t, flags=re.I)
    for short, word in ((r"rbt", "roundabout"), (r"j(?:ct|cn|unc)", "junction")):
        # after a capitalised word the short form ends its name ("Longbridge rbt")
        t = re.sub(r"(\b[A-Z][\w']* )" + short + r"\b\.?", r"\1" + word.capitalize(), t)
        t = re.sub(r"\b" + short + r"\b\.?", word, t, flags=re.I)
    # "over R. Cam": after a lower-case word or a label; "E. Knapp & R. Wenig" are initials
    t = re.sub(r"((?:\b[a-z]+|:)\s+)R\.\s?(?=[A-Z][a-z])", r"\1River ", t)
    t = re.sub(r"\b(\d+)\s?x\s+(?=[a-z])", r"\1 ", t)  # "2x cars"
    t = re.sub(r"\b([NSEW])-?bound\b", lambda m: COMPASS[m.group(1)] + "bound", t)
    # a distance before a side or "off" measures the gap, no object and no count
    t = re.sub(r"\b\d+(?:\.\d+)?\s?(?:m|km|metres|meters|yds|yards|mi|miles|ft|feet)\s+(?=(?:"
               r"[NSEW]{1,2}|north|south|east|west|northeast|northwest|southeast|southwest|off)\b)",
               "", t, flags=re.I)
    t = measured_ways(t)  # "200 m up the road from X": along the road, near X
    # so before "from": "about 10 metres from the clubhouse", "20 m up from X" place the
    # target a short way from the place (near it), which no route starts at
    return re.sub(r"\b\d+(?:\.\d+)?\s?(?:m|km|metres|meters|yds|yards|mi|miles|ft|feet)\s+"
                  r"(?:(?:up|down|along|away|back|on)\s+)?from\b", "a short distance from", t,
                  flags=re.I)


def _on_its_roof(value: str) -> str:
    """"grey tarp on flat roof": what lies on a roof and is no map object is what is to be
    seen; the building under it is sought, with that roof (the thing's colour is not the
    roof's)."""
    m = re.match(r"(?P<thing>[^,]+?)\s+on\s+(?:the\s+|a\s+|its\s+)?(?P<roof>(?:[\w-]+\s+){0,2}"
                 r"roof)\b(?P<rest>.*)$", value, re.I)
    if m is None or object_word(m.group("thing").split()[-1].lower()) is not None:
        return value
    return f"building with {m.group('roof')}{m.group('rest')}"


# a lower-case node of the road network after a name ends that name ("Gravelly Hill
# interchange" is the interchange called so)
_ROAD_NODES = ("interchange", "roundabout", "junction", "flyover", "viaduct")


def _terse(value: str) -> str:
    """A target field's telegraphic parts as phrases: "1 silver 1 black" (the colours of a
    counted group) is "silver and black"; a part opening with a side ("E side of A38") is "on the
    east side of A38"; "northbound carriageway M6" is on the M6 (the direction of travel
    locates nothing)."""
    def colours(m: re.Match[str]) -> str:
        said = re.findall(r"\d+\s+([a-z]+)", m.group(0))
        return " and ".join(said) if all(colour_of(c) for c in said) else m.group(0)
    t = re.sub(r"\b\d+ [a-z]+(?: (?:and )?\d+ [a-z]+)+\b", colours, value)
    t = re.sub(r"(,\s*)((?:[NSEW]{1,2}|north|south|east|west|northeast|northwest|southeast|"
               r"southwest)\s+"
               r"(?:side|end|edge)\s+of)\b", r"\1on the \2", t)
    t = re.sub(r"(?:(?:north|south|east|west)bound\s+)?carriageway\s+(?:of\s+)?(?:the\s+)?"
               r"(?=[A-Z0-9])", "on the ", t)
    return re.sub(r"(\b[A-Z][\w']*\s+)(" + "|".join(_ROAD_NODES) + r")\b",
                  lambda m: m.group(1) + m.group(2).capitalize(), t)


def _restates(seen: str, sentence: str) -> bool:
    """A terse sentence opening with the sought object's own class noun, no article ("Bldg
    approx 3 storey, ..." after a target field that sought a building), goes on describing it."""
    first = sentence.split(maxsplit=1)[0].lower() if sentence.strip() else ""
    noun = object_word(first)
    return noun is not None and noun == object_word(seen.split(maxsplit=1)[0].lower())


def order_as_description(text: str) -> str:
    """The order written as a description: the sought field first, then each area and where it
    was last seen, then the rest; the task field goes when another field states the target, and
    closing instructions go. Text that is no tasking order passes unchanged."""
    fields = _fields(text)
    if fields is None:
        return text
    sought = any(lb in _SOUGHT_LABELS for lb, _v in fields)
    first: list[str] = []
    rest: list[str] = []
    for label, value in fields:
        head, *more = re.split(r"(?<=[.!?])\s+", value)
        head = head.rstrip(" .;")
        if label in _SOUGHT_LABELS:
            seen = _terse(_on_its_roof(_REGISTRATION.sub('', head)))
            while seen != head and more and _restates(seen, more[0]):
                seen += ", " + more.pop(0).rstrip(" .")  # "Bldg approx 3 storey, ...": the same
            first.append(f"Target: {seen}.")
            first.extend(more)
            continue
        if label in _ORDER_LABELS:
            if not sought:
                rest.append(head[:1].upper() + head[1:] + ".")
        elif label in _AREA_LABELS:
            rest.extend(_areas(head))
        elif label in _SEEN_LABELS:
            the = "the " if head[:1].isupper() and not head.startswith("The ") else ""
            rest.append(f"Location: {the}{head}.")
        else:
            rest.append(head + ".")
        rest.extend(more)
    return " ".join(s for s in first + rest if not _INSTRUCTION.match(s))

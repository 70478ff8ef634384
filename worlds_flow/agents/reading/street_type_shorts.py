"""Street types shortened before a Portuguese or Spanish street name, as locals write them on
signs and in notes ("R. do Bonjardim" for Rua do Bonjardim, "Av. Dom João II", "Pc. Almeida
Garrett" for Praça de Almeida Garrett, "Lg. dos Lóios", "Tv. do Carmo"; lower case too:
"along av. dom joao ii"). Left as written, the abbreviation's period ends the sentence in
mid-name, so the anchor is read as "R" or "Pc" and the name is lost. The short form is written
as the word it stands for, so the name is the map's and its class is read from it (a "Rua" a
street, a "Praça" a square). "R." is also a person's initial ("Bäckerei E. Knapp & R. Wenig"):
it is read as Rua only before the particle or title a Portuguese street name goes on with
("R. da Alegria", "R. Dom João IV"), or before a name of two or more capitalised words (a
person's: "R. Vasco Moniz") that no river word follows, where no "&" or "and" before it makes it
one of a list of initials. "R." before a one-word name stays a river ("over R. Cam", as the gold
reads it; `tasking.trade_words`).
"""

from __future__ import annotations

import re

# The short forms and the generic word each stands for
_FULL = {"r": "rua", "av": "avenida", "pc": "praça", "pç": "praça", "pça": "praça",
         "pca": "praça", "lg": "largo", "tv": "travessa", "trav": "travessa"}
# What a Portuguese street name goes on with after its generic word: a particle or a title
_NAME_GOES_ON = (r"(?:d[aeo]s?|d'|dom|dona|santa|santo|s[ãa]o|padre|infante|conde|duque"
                 r"|rei|rainha|general|doutor|professor)\b")
_CAP_WORD = r"[^\W\d_a-z][^\W\d_]+"
# "R. Vasco Moniz", "R. Cândido dos Reis": two or more capitalised name words (a particle may
# join them), then none more and no river word (in its case as written: the pattern below reads
# the other short forms in either case)
_PERSON_NAMED = (r"(?-i:(?<!&\s)(?<!\band\s)(?P<rp>R)\.\s+(?=" + _CAP_WORD + r"(?:\s+"
                 + r"(?:d[aeo]s?\s+)?" + _CAP_WORD + r")+(?![^\W\d_])(?!\s+" + _CAP_WORD
                 + r")(?!\s+(?:river|stream|brook|canal)\b)))")
_SHORT = re.compile(
    r"(?<![\w.])(?:(?P<r>[Rr])\.\s+(?=" + _NAME_GOES_ON + r")|" + _PERSON_NAMED +
    r"|(?P<other>[Aa][Vv]|[Pp][Cc]|[Pp][Çç]|[Pp][Çç][Aa]|[Pp][Cc][Aa]|[Ll][Gg]|[Tt][Vv]"
    r"|[Tt][Rr][Aa][Vv])\.\s+(?=[^\W\d_]))", re.I)


def street_types_in_full(text: str) -> str:
    """The text with each shortened street type before a name written in full (see the
    module); its case is kept ("R." -> "Rua", "av." -> "avenida")."""
    return _SHORT.sub(_in_full, text)


def _in_full(m: re.Match[str]) -> str:
    short = m.group("r") or m.group("rp") or m.group("other")
    word = _FULL[short.lower()]
    return (word.capitalize() if short[0].isupper() else word) + " "

# A second unseen check set on porto_centre (Porto's centre on both banks of the Douro): 15
# hand-written missions (5 easy, 5 medium, 5 hard), written like CityRefer descriptions by five
# imagined annotators, three missions each:
#   A terse (000, 005, 011): a name or a class and one cue, no verb;
#   B chatty (001, 006, 014): long, hedged, polite ("I'd say around", "thanks a lot");
#   C gives directions from a street or square (002, 007, 012): "start from", "walking along";
#   D compares sizes (003, 008, 013): "half the size of a football pitch", "a bit smaller than",
#     "more than three times the size of the church";
#   E counts (004, 009, 010): "one square", "there is 1 football pitch", "two fountains".
# Map-only cues, no colours: Portuguese OSM names (Igreja da Serra do Pilar, Largo de Aviz, Jardim
# Arnaldo Gama, Praça da Liberdade, Praça das Cardosas, Silo Auto, Largo de São Domingos, Sé do
# Porto, Jardim de Fradelos, Capela de Fradelos, Rua do Carmo, Igreja do Carmo, Cais da Alfândega,
# Parque Municipal das Virtudes, Praça da Ribeira, Miradouro da Bataria da Vitória, Igreja da
# Vitória, Recolhas, Rua da Alegria, Jardim do Morro, Praça da Academia); relations next_to,
# south_of, west_of, along, near, between (x2); sizes against real areas (about 2300, 1750, 3400,
# 1000, a bit over 500, about 5000, roughly 2800, around 3200 m2; smaller than a neighbour, more
# than three times a church); tags (multi-storey parking, sport=soccer); superlatives (the smaller
# of two fountains, the tree nearest a church, the nearest of three car parks of one name).
# Targets: 12 that are not buildings (garden x2, square x4, car park x3, football pitch, fountain,
# tree) and 3 churches; none of them a target of an earlier porto_centre set
# (configs/bench/episodes/porto_centre-*.json, ids checked). target_xy is
# worlds_flow.geo.commitment_point(footprint); starts 180-470 m away at 50 m AGL, facing the target.
# Written by a helper (blind21p) blind to the grounding and reading rules (issue 11); keep it out
# of rule development. Every stated fact is in meta.facts and verified on the map with a
# uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/porto_centre-unseen-v2.json
# and each directional / between / superlative / size / count fact was also measured over the SWS
# (distances in metres, local ENU; dx/dy are target centroid minus anchor centroid; between angles
# are anchor-target-anchor at the target centroid to each anchor's nearest point; the same lines
# are in each mission's meta.verified):
#   000 area 781 m2; next_to: 0.0 m from Largo de Aviz (osm:way/98835820); target vs anchor dx +21 dy +7 m; objects passing the non-superlative facts: 1 [('osm:way/98835889', 781, 0)]; satisfying all: ['osm:way/98835889']
#   001 area 2345 m2; objects passing the non-superlative facts: 1 [('osm:way/211464813', 2345, 0)]; satisfying all: ['osm:way/211464813']
#   002 area 1752 m2; south_of: 40.7 m from Praça da Liberdade (osm:way/215135702); target vs anchor dx -12 dy -102 m; objects passing the non-superlative facts: 1 [('osm:way/210859046', 1752, 0)]; satisfying all: ['osm:way/210859046']; plazas named Praça das Cardosas (id, m2): [('osm:way/210859046', 1752), ('osm:way/701396884', 385)]
#   003 area 3404 m2; objects passing the non-superlative facts: 1 [('osm:way/128828724', 3404, 0)]; satisfying all: ['osm:way/128828724']; parking named Silo Auto: [('osm:way/128828724', 'multi-storey', 3404)]
#   004 area 1003 m2; objects passing the non-superlative facts: 1 [('osm:way/338614285', 1003, 0)]; satisfying all: ['osm:way/338614285']
#   005 area 529 m2; near: 7.4 m from Sé do Porto (osm:way/210461448); target vs anchor dx -62 dy +11 m; objects passing the non-superlative facts: 1 [('osm:way/210470763', 529, 0)]; satisfying all: ['osm:way/210470763']; parks/gardens within 20 m of the Sé (m, id, name, m2): [(7.4, 'osm:way/210470763', 'Jardim da Sé', 529), (17.1, 'osm:way/223053148', None, 92)]
#   006 area 425 m2; next_to: 2.5 m from Jardim de Fradelos (osm:way/290578113); target vs anchor dx -30 dy -61 m; objects passing the non-superlative facts: 1 [('osm:way/290575169', 425, 0)]; satisfying all: ['osm:way/290575169']; places of worship within 30 m of the Jardim de Fradelos: [(2.5, 'osm:way/290575169', 'Capela de Fradelos')]
#   007 area 509 m2; along: 10.7 m from Rua do Carmo (osm:way/258853579); target vs anchor dx +29 dy +28 m; next_to: 0.0 m from Igreja do Carmo (osm:way/229772731); target vs anchor dx -17 dy +1 m; west_of: 0.0 m from Igreja do Carmo (osm:way/229772731); target vs anchor dx -17 dy +1 m; objects passing the non-superlative facts: 1 [('osm:way/229772732', 509, 0)]; satisfying all: ['osm:way/229772732']; Igreja do Carmo along Rua do Carmo: PASS, 17.0 m; target 10.7 m from Rua do Carmo; places of worship within 40 m of the Igreja do Carmo: [(0.0, 'osm:way/229772732', 'Igreja dos Carmelitas')]
#   008 area 5044 m2; next_to: 0.0 m from Cais da Alfândega (osm:way/216271676); target vs anchor dx +4 dy +23 m; next_to: 0.0 m from Parque de Estacionamento do Centro de Congressos da Alfândega (osm:relation/2884358); target vs anchor dx +143 dy -88 m; objects passing the non-superlative facts: 1 [('osm:way/216271678', 5044, 0)]; satisfying all: ['osm:way/216271678']; car parks within 40 m of the Cais da Alfândega (m, id, m2): [(0.0, 'osm:relation/2884358', 5782), (0.0, 'osm:way/216271678', 5044), (36.2, 'osm:way/216228167', 57), (37.9, 'osm:way/216228166', 100)]
#   009 area 274 m2; next_to: 0.0 m from Parque Municipal das Virtudes (osm:relation/3251867); target vs anchor dx +53 dy +62 m; objects passing the non-superlative facts: 1 [('osm:way/216157594', 274, 0)]; satisfying all: ['osm:way/216157594']; pitches within 30 m of the park (m, id, sport, m2): [(0.0, 'osm:way/216157594', 'soccer', 274)]
#   010 area 10 m2; next_to: 0.0 m from Praça da Ribeira (osm:way/239012583); target vs anchor dx -2 dy +11 m; candidates by area (m2, id): [(10, 'osm:way/223780519'), (35, 'osm:way/211268191')]; objects passing the non-superlative facts: 2 [('osm:way/211268191', 35, 0), ('osm:way/223780519', 10, 0)]; satisfying all: ['osm:way/223780519']; water within 5 m of Praça da Ribeira (m, id, name, m2): [(0.0, 'osm:way/211268191', 'Fonte da Praça da Ribeira', 35), (0.0, 'osm:way/223780519', 'Fonte do Cubo', 10)]; within the square's outer ring: [('osm:way/211268191', False), ('osm:way/223780519', True)]; Fonte da Praça da Ribeira share inside the square 0%
#   011 point; inside: 0.0 m from Miradouro da Bataria da Vitória (osm:way/211112742); target vs anchor dx +8 dy +3 m; distance: 11.6 m from Igreja da Vitória (osm:way/211107606); target vs anchor dx -7 dy -19 m; 3 candidates by distance to the anchor (m, id): [(11.6, 'osm:node/2420392693'), (20.8, 'osm:node/2420392683'), (23.5, 'osm:node/2420392646')]; objects passing the non-superlative facts: 3 [('osm:node/2420392646', 0, 23.5), ('osm:node/2420392683', 0, 20.8), ('osm:node/2420392693', 0, 11.6)]; satisfying all: ['osm:node/2420392693']
#   012 area 999 m2; along: 7.7 m from Rua da Alegria (osm:way/252526950); target vs anchor dx -10 dy +78 m; distance: 207.6 m from Capela de Fradelos (osm:way/290575169); target vs anchor dx +208 dy +125 m; 1 candidates by distance to the anchor (m, id): [(207.6, 'osm:way/294605508')]; objects passing the non-superlative facts: 1 [('osm:way/294605508', 999, 207.6)]; satisfying all: ['osm:way/294605508']; car parks named Recolhas by distance to the Capela de Fradelos (m, id): [(207.6, 'osm:way/294605508'), (337.9, 'osm:way/287905963'), (518.7, 'osm:way/365777974')]; Recolhas car parks along Rua da Alegria segments: ['osm:way/294605508']
#   013 area 2841 m2; between: 0.0 m from Igreja da Serra do Pilar (osm:way/98835889); target vs anchor dx -21 dy -7 m; between: 30.7 m from Jardim do Morro (osm:way/98836111); target vs anchor dx +72 dy +114 m; angle anchor-target-anchor (nearest points from the target centroid) 176 deg; objects passing the non-superlative facts: 1 [('osm:way/98835820', 2841, 0)]; satisfying all: ['osm:way/98835820']; church m2 781, ratio 3.6
#   014 area 3164 m2; between: 28.5 m from Praça da Academia (osm:way/229671302); target vs anchor dx -35 dy +86 m; between: 20.2 m from Igreja do Carmo (osm:way/229772731); target vs anchor dx -2 dy -76 m; angle anchor-target-anchor (nearest points from the target centroid) 179 deg; objects passing the non-superlative facts: 1 [('osm:way/708946360', 3164, 0)]; satisfying all: ['osm:way/708946360']
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/porto-unseen-v2.yaml
name: porto-unseen-v2
episodes:
  - episodes/porto_centre-unseen-v2.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  # The CityNav protocol budget, the same as the suite (configs/bench/real-maps.yaml): the policy
  # plans its sensing under the budget it is scored at (worlds_flow/planning/budget.py).
  contract: {action_budget: 200}

# An unseen check set on porto_centre (a real Portuguese city centre, both banks of the Douro):
# 15 hand-written missions (5 easy, 5 medium, 5 hard), written like CityRefer descriptions by an
# English-speaking annotator who names places as the map shows them (Portuguese OSM names with
# accents: Praça da Batalha, Praça de Gomes Teixeira, Praça dos Poveiros, Largo Diocleciano
# Monteiro, Avenida da República, Rua de Santa Catarina, Rua de Fernandes Tomás, Rua de Sá da
# Bandeira, Igreja Paroquial de Santo Ildefonso, Capela das Almas, Capela da Lada, Jardim do Morro,
# Jardim de João Chagas, Fonte dos Leões, Parque Infantil das Fontaínhas, Miradouro da Bataria da
# Vitória, Associação Comercial do Porto, AETP - Creche e Jardim Infantil do Torne ...), with
# map-only cues: names, relations - beside (next_to), in the middle of / inside, on the corner of,
# on (along), between, north side of, just beside (near), touching -, sizes against real areas
# (almost 5000, about 450, < 400 (little), about 850, roughly 350, about 570, about 1250, about
# 470, nearly 3000 m2), storey counts (8, 8), tags (football = sport=soccer, hotel =
# tourism=hotel, playground), superlatives (the larger of two car parks of one name, the tree
# closest to a church, the tallest building on a street); no colours.
# Targets: 11 that are not buildings (park, square, fountain, playground, pond, football pitch,
# tree x2, car park, garden, grass area) and 4 buildings (two churches, a hotel, an 8-storey
# block), none of them a target of the porto missions in real-maps-v1 or porto_centre-v1 (ids
# checked). target_xy is worlds_flow.geo.commitment_point(footprint); starts 200-420 m away at
# 50 m AGL, facing the target.
# Written by a helper (blind14) blind to the grounding and reading rules (issue 11); keep it out
# of rule development. Every stated fact is in meta.facts and verified on the map with a
# uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/porto_centre-unseen-v1.json
# (for 007 the geometric check of next_to the Miradouro answered UNKNOWN, so the fact is near;
# the 3.4 m gap was measured by hand), and each directional / between / superlative / size fact
# was also measured by hand over the SWS (distances in metres, local ENU, bearings clockwise
# from north; the same lines are in each mission's meta.verified):
#   000 area 14098 m2; 3.4 m from Avenida da República (way/98836035); parks named Jardim do Morro: 1; park centroid y -366 (south of the river, Gaia)
#   001 area 4775 m2 (4000-5500); 0.0 m from the Teatro Nacional São João; plazas named Praça da Batalha: 1
#   002 area 50 m2; share of its footprint inside Praça de Gomes Teixeira 100%; fountain centroid 7.9 m from the square's centroid; water objects named Fonte dos Leões: 1
#   003 area 466 m2 (350-600); 2.7 m from the Alameda das Fontaínhas; Alameda bounds x 462..703, playground centroid x 719 (past the east end); parks named Parque Infantil das Fontaínhas: 1
#   004 area 228 m2 (< 400); 5.2 m from Rua de Santa Catarina (way/26119759), 4.7 m from Rua de Fernandes Tomás (way/747471006); those two streets meet 0.0 m apart; places of worship named Capela das Almas: 1
#   005 area 851 m2 (600-1100); share inside the Jardim de João Chagas 100%; 1.7 m from the António Nobre memorial (node); water objects inside the park: ['osm:way/218093616']
#   006 area 354 m2 (250-450); sport=soccer; share inside the school grounds 100%; pitches inside the school: [('osm:way/294423523', 'soccer', 354)]
#   007 area 572 m2 (450-700); 3.4 m from the Miradouro da Bataria da Vitória; places of worship within 60 m of the Miradouro (id, name, m2, m): [('osm:way/211107606', 'Igreja da Vitória', 572, 3.4)]
#   008 building:levels 8.0; tourism=hotel; 0.0 m from the square; hotel vs square: dx -34 dy +60 m (bearing 330); buildings within 15 m of the square with levels >= 6: [('osm:way/399885591', 8.0)]
#   009 trees inside Praça dos Poveiros: ['osm:node/2307251919']; square area 1719 m2
#   010 car parks named Hospital Ordem São Francisco (id, m2, m from the Associação Comercial do Porto): [('osm:way/210677154', 692, 12.8), ('osm:way/210681258', 1244, 0.0)]; the larger is the target
#   011 area 469 m2 (350-600); 2.3 m from the Ateliers da Lada, 0.0 m from the Capela da Lada, 2.0 m from the Largo Diocleciano Monteiro; angle Ateliers-garden-Largo 174 deg; other parks/gardens within 60 m of the Ateliers (id, m2, angle): [('osm:way/210540351', 337, 29), ('osm:way/210544152', 862, 81), ('osm:way/210544909', 374, 48), ('osm:way/226828691', 349, 18), ('osm:way/226828712', 54, 62), ('osm:relation/3225191', 5976, 1)]; 36.1 m from the Douro
#   012 trees nearest the Igreja Paroquial de Santo Ildefonso (m): [4.2, 13.4, 16.7, 16.8]; the first is the target; church 70.2 m from Praça da Batalha, church vs square bearing 24 (dy +118 m: north, uphill end)
#   013 buildings within 15 m of Rua de Sá da Bandeira (8 segments), most levels first (levels, m, id): [(8.0, 13.5, 'osm:way/394997372'), (5.0, 6.9, 'osm:way/395125614'), (5.0, 6.4, 'osm:way/395125612'), (4.0, 11.6, 'osm:way/394975726')]; the 8-level one is the target, 13.5 m from segment osm:way/715176796
#   014 area 2927 m2 (2500-3300); 0.0 m from the ISLA, 0.0 m from the AETP creche; angle ISLA-grass-creche 174 deg; other grass within 60 m of the ISLA (id, m2, angle): [('osm:way/488333353', 257, 33), ('osm:way/488333392', 97, 99), ('osm:way/488490798', 223, 18)]; centroid y -475 (south bank, Gaia)
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/porto-unseen-v1.yaml
name: porto-unseen-v1
episodes:
  - episodes/porto_centre-unseen-v1.json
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

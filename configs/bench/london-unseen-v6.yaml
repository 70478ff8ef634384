# A sixth unseen check set on london_city: 20 hand-written missions (7 easy, 7 medium, 6 hard),
# written like CityRefer descriptions with map-only cues: names (Thomas More Gardens, Fountain
# Court, Goldsmiths' Hall, Brooke's Market, Fann Street Wildlife Garden, St Etheldreda's, St Paul's
# Cathedral Choir School; anchors St Mary-le-Bow, Elm Court, Breams Buildings, Plaisterers' Hall,
# Christopher Hatton Primary School, New Square, Beech Gardens, Christchurch Greyfriars, Panyer
# Alley, Noble Street, London Central Markets), relations - along, east of, next to, west side of,
# inside, south of, between, beside a street -, sizes against real areas (about 500 m2 / two
# tennis courts, under 400 m2, over 3000 m2, about 1000 m2, under 100 m2, about 230 m2, ten times
# the size, a bit under 600 m2, around 2,700 m2), storey counts (5, 5), tags (playground, industrial
# plot, school grounds), counts (five trees, eleven trees, four gardens, two plots) and
# superlatives (bigger, nearest to, tallest, smallest, closest to); no colours. Five imagined
# annotators (meta.annotator): A terse, B chatty, C gives directions from a street, D compares
# sizes, E counts. Targets: 15 that are not buildings (garden/park x6, plaza x4, playground, school
# grounds, fountain, tree, industrial plot) and 5 buildings (a livery hall, a church, a hall
# without its name, a lone church tower, the tallest block on a square), none of them a target of
# london_city-v1 or london-unseen v1-v5 (target ids checked). Written by a helper (blind14l) blind
# to the grounding and reading rules (issue 11); keep it out of rule development. Every stated
# fact is in meta.facts and verified on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/london_city-unseen-v6.json
# target_xy is geo.commitment_point(footprint) (WorldObject.scoring_point); starts 180-490 m away
# at 50 m AGL, yaw towards the target. Each directional / between / superlative / size / count
# fact was also measured by hand over the SWS (distances in metres, local ENU, bearings from
# north; the same lines are in each mission's meta.verified):
#   000 Thomas More Gardens: the only park of that name; 7046 m2; 22 m from the Barbican Centre
#   001 Fountain Court plaza 1709 m2; Fountain Court Fountain (way/562340762) 0.0 m away, in a hole inside the court's outer ring; 5 trees inside
#   002 Goldsmiths' Hall 5.6 m from Gresham Street; centroid (543,-144); nearest point of Gresham Street (551,-114) (north of the street = left walking east)
#   003 Brooke's Market 544 m2 (a tennis court is 261 m2); the only plaza of that name
#   004 Fann Street Wildlife Garden 0.6 m from Fann Street; 5 trees inside; 2459 m2
#   005 St Etheldreda's 14.3 m from Ely Place
#   006 Choir School vs St Paul's Cathedral: dx +117 dy -8 m (bearing 94); 0.0 m from St Paul's Churchyard (garden)
#   007 Bow Churchyard 0.0 m from St Mary-le-Bow, dx -24 dy +5 m (bearing 281) (west of it); 10.5 m from Cheapside; other plazas within 150 m of the church: []
#   008 Elm Court Fountain covered by Elm Court garden: True; centroids 1.5 m apart; water objects in the garden: ['osm:way/562339287']; the other named fountain (Fountain Court Fountain) is 87 m away
#   009 garden 364 m2, 4.1 m from Breams Buildings, 1.4 m from Mac's Place; other parks within 300 m (area, m to Breams Buildings): [(27, 265.9, 'osm:way/778797460'), (233, 242.8, 'osm:way/30610284'), (322, 64.6, 'osm:way/611252214'), (604, 159.4, 'osm:way/779528963'), (649, 203.6, 'osm:way/30313502'), (2710, 125.2, 'osm:way/4075108')]
#   010 Barber-Surgeons' Hall 5 levels; 1.4 m from the garden (3267 m2, centroid x 601), 2.6 m from the car park (1054 m2, x 643); hall x 627 (between; check_relation between PASS); 7.3 m from Monkwell Square, 37 m from London Wall
#       look-alike: the other 5-level building by the garden (way/156193763) is 3.3 m from the car park and 0.0 m from the garden, and not between them (check_relation between FAIL)
#   011 tower 42 m2, 5 levels, 5.7 m from Castle Baynard Street
#   012 Plaisterers Garden vs Plaisterers' Hall: dx +14 dy -35 m (bearing 158); 1.0 m apart; 7.4 m from Noble Street
#   013 playground 235 m2, 100% of it inside the school polygon; other playgrounds on the map, m from the school: [(191, 'osm:way/701310516')]
#   014 parks next to New Square: way/4075111 3647 m2 and way/611252214 322 m2 (ratio 11.3); small one dx +38 dy +20 m (bearing 62) (east)
#   015 11 trees in Beech Gardens; m to Frobisher Crescent: nearest 42.6 (osm:node/3079326852), next 50.2, 61.4
#   016 plaza centroid x 309 between churchyard x 273 and garden x 323; touches both (0.0, 0.0 m); 2.1 m from King Edward Street
#   017 buildings next to the Panyer Alley plaza by levels: 8 (target), 6, 6, 1 (+2 untagged); Panyer Alley 0.0 m; St. Paul's subway entrance node/1649365732 0.0 m from the plaza
#   018 gardens along Noble Street (area m2, m to London Wall): St Olave Silver Street 561 / 14, Plaisterers Garden 672 / 27, St John Zachary 681 / 136, St Anne & St Agnes 1097 / 92
#   019 industrial landuse on the map: [(686, 'osm:way/442775567'), (2685, 'osm:way/646298325'), (2749, 'osm:way/447297614')]; m to London Central Markets: CHP 15, Back Hill Substation 563
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/london-unseen-v6.yaml
name: london-unseen-v6
episodes:
  - episodes/london_city-unseen-v6.json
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

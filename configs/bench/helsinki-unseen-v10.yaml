# The tenth unseen check set on helsinki_centre: 15 hand-written missions (5 easy / 5 medium /
# 5 hard), a generality check of issue 11, kept unmeasured on its branch and measured once by the
# lead. Written BLIND to the grounding and reading rules (the writer opened nothing under
# worlds_flow/agents, tests/agents or prompts, nor the git log of reading or grounding fixes, and
# ran no mission, no interpret() and no ground()). Openings differ from every earlier set on every
# map (no first three words shared, punctuation ignored); no target of any earlier set is reused.
# Annotators' habits, mostly ones earlier sets have few of: a Swedish name where the map's name is
# Finnish, the object's own name:sv (000 'Ögat' for Silmä, 003 'aleksis kivi' for Aleksis Kiven
# muistopatsas); a Finnish name with its English gloss in brackets (001 'Hei vaan (Hi)', 006
# 'Suomen Pankin suihkukaivo (the Bank of Finland fountain)', 009 'Saksalaisten sotilaiden hauta
# (German soldiers' grave)'); a Finnish generic kept with the English one after it (002 'the
# Kolmikulma park', 008 'the Kaisaniemen puisto park'); a local nickname (007 'Marskin patsas', the
# loc_name) and an alt_name (002 'Diana', 008 'Ida Aalbergin muistomerkki'); terse lower-case
# labels with a place or street (003 'aleksis kivi statue, rautatientori', 011 'keva building,
# eight storeys, unioninkatu'); a hedge (002 "I'm fairly sure it's the ..."); a two-sentence
# instruction whose second sentence names the target's class only (005 "It's a fountain."); a
# question with its anchor introduced first (014 'X is an artwork in ... -- which tree stands
# nearest it?'); distance plus compass direction (009 'about 45 m south-west of the Finnish
# soldiers' grave'); approximate distances (006 'about 20 m', 007 'some 15 m', 008 'roughly 15
# m'); 'wedged between A and B' (013); 'at the corner of A and B' (004); a pick among a counted
# group (010 'of the four Lantern Carriers ... the one nearest X'); a superlative of size with a
# size in m2 and a ratio (012 'the smallest lawn ... under 50 m2, about a tenth the size of the
# next one up'); storeys in words (011 'eight storeys', 013 'three-storey'); a tag as a word (004
# 'Lutheran', denomination); a class-only anchor (009 'the Finnish soldiers' grave', 010 'the VR
# 100th-anniversary plaque', 010 'the station front'); a target by its class only (012, 014).
# No direction from the start.
# Map-only cues: names (name, name:sv, name:en, alt_name, loc_name); relations (inside, near, next
# to, at the corner of, between, south-west of); tags (artwork_type sculpture / statue / fountain,
# memorial statue / sculpture / grave, denomination lutheran); storey counts (building:levels);
# sizes; no colours or appearance.
# Thirteen targets are not buildings: eight artworks (000, 001, 002 statue, 003, 005 and 006
# fountains, 010), three memorials (007 equestrian statue, 008, 009 grave), a place of worship
# (004, a node), a lawn (012) and a tree (014); two are buildings (011, 013).
# target_xy is worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where
# CityNav measures success; starts are 246-416 m from the target, over land (a building within
# 120 m and a mapped object within 30 m), at 50 m AGL.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/helsinki_centre-unseen-v10.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/4687717518 (poi, artwork): name Ögat; artwork_type=sculpture; inside Kasarmitori (osm:relation/8924786, gap 0.0 m); Ögat is the sculpture's name:sv (name Silmä, name:en The Eye); start 249 m
#   001 easy   osm:node/5279796019 (poi, artwork): name Hei vaan; artwork_type=sculpture; inside Esplanadinpuisto (osm:way/28328802, gap 0.0 m); name:en is Hi (the bracketed gloss); start 336 m
#   002 easy   osm:node/4687717519 (poi, artwork): name Diana; artwork_type=statue; inside Kolmikulma (osm:way/123911186, gap 0.0 m); Diana is the alt_name (name Tellervo, Tapion tytär (Diana)); Kolmikulma is leisure=park; start 342 m
#   003 easy   osm:node/60131847 (amenity, artwork): name Aleksis Kivi; memorial=statue; near Rautatientori (osm:relation/2919118, gap 9.4 m); Aleksis Kivi is the name:sv (name Aleksis Kiven muistopatsas); amenity=artwork, tourism=artwork; start 416 m
#   004 easy   osm:node/4034025843 (place_of_worship, christian): name Hehku; denomination=lutheran; at_corner_of Annankatu (osm:way/317000781, gap 17.2 m); at_corner_of Bulevardi (osm:way/42919371, gap 20.4 m); denomination=lutheran; religion=christian; start 366 m
#   005 medium osm:node/5370304218 (poi, artwork): name Nereidi; artwork_type=fountain; near Forum (osm:way/289767497, gap 0.0 m); Forum (osm:way/289767497) is building=retail ('shopping centre'); the point lies on its footprint; start 378 m
#   006 medium osm:node/5297663637 (poi, artwork): name The Bank of Finland fountain; artwork_type=fountain; next_to Suomen Pankki (osm:way/17359600, gap 4.1 m); near Rauhankatu (osm:way/42264436, gap 17.8 m); The Bank of Finland fountain is the name:en (name Kuparikonstruktio, Suomen Pankin suihkukaivo); Suomen Pankki (osm:way/17359600) is building=office; 17.8 m = 'about 20 m'; start 293 m
#   007 medium osm:way/59148128 (poi, memorial): name Marskin patsas; memorial=statue; inside Mannerheimin aukio (osm:relation/2919214, gap 0.0 m); near Kiasma (osm:way/8042215, gap 15.2 m); Marskin patsas is the loc_name (name Marsalkka Mannerheimin ratsastajapatsas, 'Marshal Mannerheim's equestrian statue'); gap to Kiasma 15.2 m = 'some 15 m'; start 248 m
#   008 medium osm:node/1371700027 (poi, memorial): name Ida Aalbergin muistomerkki; memorial=sculpture; inside Kaisaniemen puisto (osm:relation/6627217, gap 0.0 m); near Suomen Kansallisteatteri (osm:way/122595207, gap 15.5 m); Ida Aalbergin muistomerkki is the alt_name (name Esirippu / Ida Aalbergin muistomerkki); 15.5 m = 'roughly 15 m'; start 246 m
#   009 medium osm:node/319920233 (poi, memorial): name German soldiers' grave; memorial=grave; inside Vanha kirkkopuisto (osm:way/28238099, gap 0.0 m); southwest_of Suomalaisten sotilaiden hauta (osm:node/464729814, gap 44.0 m); German soldiers' grave is the name:en (name Saksalaisten sotilaiden hauta); the Finnish Soldiers' Grave (osm:node/464729814, name:en) is 44.0 m away, offset (-37.4, -23.3) m = south-west; start 276 m
#   010 hard   osm:node/2116538316 (poi, artwork): name The Lantern Carriers; next_to Helsingin päärautatieasema (osm:way/122595198, gap 0.0 m); superlative distance min to VR:n 100-vuotismuistolaatta (osm:node/5371115666); four poi artwork nodes named Lyhdynkantajat (name:en The Lantern Carriers: osm:node/2116538313, 2116538315, 2116538316, 2116538318), all on the station building; gaps to VR:n 100-vuotismuistolaatta (osm:node/5371115666, memorial=plaque, name:en 100th anniversary memorial to the state railways): 4.5 m (target), 6.7, 23.6, 25.9 m; start 407 m
#   011 hard   osm:way/158569744 (building, yes): name Keva; levels 8; near Unioninkatu (osm:way/34731785, gap 10.3 m); building:levels 8 ('eight storeys'); start 385 m
#   012 hard   osm:way/581884064 (grass, grass): inside Kaisaniemen puisto (osm:relation/6627217, gap 0.0 m); area 46 m2 (<= 50); superlative area min; lawns (grass) inside Kaisaniemen puisto by area: 46 m2 (target), 464, 921, 1052, 1087 m2 ...; 46/464 = 0.099 ('about a tenth the size of the next one up'); start 316 m
#   013 hard   osm:way/87318457 (building, yes): name Heleniuksen talo; levels 3; near Sofiankatu (osm:way/123403675, gap 4.9 m); between Sunnin talo (osm:way/17426256, gap 9.3 m) and Senaatintori (osm:relation/2919121, gap 28.4 m); building:levels 3 ('three-storey'); Sunnin talo (osm:way/17426256) 9.3 m on one side, Senaatintori (osm:relation/2919121) 28.4 m; start 330 m
#   014 hard   osm:node/5147602059 (tree, broadleaved): inside Kaisaniemen puisto (osm:relation/6627217, gap 0.0 m); superlative distance min to Puun syleilyssä (osm:node/1371700033); Puun syleilyssä (osm:node/1371700033) is tourism=artwork; trees by gap to it: 28.7 m (target), 30.2, 38.2, 41.9 m; start 268 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: helsinki-unseen-v10
episodes:
  - episodes/helsinki_centre-unseen-v10.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}

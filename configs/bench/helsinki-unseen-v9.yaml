# The ninth unseen check set on helsinki_centre: 15 hand-written missions (5 easy / 5 medium /
# 5 hard), the round's MID-ROUND generality check (issue 11), kept unmeasured on its branch and
# measured once by the lead. Written BLIND to the grounding and reading rules (the writer opened
# nothing under worlds_flow/agents, tests/agents or prompts, nor the git log of reading or
# grounding fixes, and ran no mission, no interpret() and no ground()). Openings differ from every
# earlier set on every map (no first three words shared); no target of any earlier set is reused.
# Annotators' habits, mostly ones earlier sets have few of: Swedish names where the map's name is
# Finnish, each the object's own name:sv (000 'esplanadparken' for Esplanadinpuisto, 005
# 'Sjöjungfru' for Merenneito, 007 'De tre genierna' for Kolme Geniusta, 014 'Vänskapsdagens
# minnesten' for Ystävyyspäivän muistokivi); a Finnish generic left in (009 'the botanic puisto',
# 011 'the tuomiokirkko', 001 'Kaisaniemen kasvitieteellinen puutarha, the botanic garden'); an
# ALL-CAPS label (001 'KOTKIA'); terse, lower case (000, 009, 010 opening with the school's name
# in lower case); typos (005 'infront', 'resturant', 014 'accross'); a question (002, 013); a
# hedge (002 'I think'); 'at the foot of X' (008 the Kansallisarkisto); 'a minute's walk from X'
# (006, 34.9 m from Hotelli Torni); a parenthesis with a map fact (006 '(the one with thirteen
# storeys)', 009 '(there is a bigger one right beside it)'); a semicolon list (007); a storey
# count as 'ground plus four' (012, building:levels 5) and in words (006 'thirteen storeys'); an
# anchor known by its class only (005 'the little basin', 010 'the other' car park); a target by
# its class only (002, 009, 010, 011, 012's opening, 013); sizes in m2 (009 about 100, 010 about
# 100, 011 about 1700) and as a fraction of a look-alike (010 'well under half the size of the
# other', 0.40); a count with a pick (010 'two car parks ... the smaller'); a superlative (013
# 'which tree stands closest to X'); two-place relations ('at the corner of A and B' 004 and
# 012, 'where A meets B' 011); 'inside' (000, 001, 009, 013, 014), 'right by' (003), 'on X' (002,
# 007), an approximate distance (014 'about 30 m'). No direction from the start.
# Map-only cues: names (name, name:sv, name:en); relations (inside, near, next to, at the corner
# of); tags (memorial statue / bust / war_memorial, artwork_type sculpture / fountain / dwarf,
# surface sett); a storey count (building:levels); sizes; no colours or appearance.
# Fourteen targets are not buildings: two memorials (000 statue, 003 bust), a monument (002), five
# artworks (001, 005, 006 fountain, 007, 008 dwarf), a place of worship (004, a node), a pond
# (009), a car park (010), a square (011), a tree (013) and a memorial stone (014); one is a
# building (012). target_xy is worlds_flow.geo.commitment_point(footprint)
# (WorldObject.scoring_point), where CityNav measures success; starts are 202-445 m from the
# target, over land (a building within 120 m and a mapped object within 30 m), at 50 m AGL.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/helsinki_centre-unseen-v9.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/2859834378 (poi, memorial): name Eino Leino; memorial=statue; inside Esplanadinpuisto (osm:way/28328802, gap 0.0 m); Esplanadparken is the park's name:sv (name Esplanadinpuisto); start 295 m
#   001 easy   osm:node/2636972783 (poi, artwork): name Kotkia; artwork_type=sculpture; inside Kaisaniemen kasvitieteellinen puutarha (osm:way/122869882, gap 0.0 m); start 269 m
#   002 easy   osm:node/5240070521 (poi, monument): memorial=war_memorial; near Kasarmitori (osm:relation/8924786, gap 1.9 m); historic=monument, name Valon tuoja - Talvisodan kansallinen muistomerkki (the national Winter War memorial); start 202 m
#   003 easy   osm:node/5297732692 (poi, memorial): name Aleksanteri I; memorial=bust; near Kansalliskirjasto (osm:way/122595247, gap 12.3 m); start 310 m
#   004 easy   osm:node/4429078851 (place_of_worship, christian): name House Seurakunta; at_corner_of Kaisaniemenkatu (osm:way/34144204, gap 12.5 m); at_corner_of Fabianinkatu (osm:way/26674838, gap 12.6 m); start 445 m
#   005 medium osm:node/5279788935 (poi, artwork): name Sjöjungfru; inside water (osm:way/546837509, gap 0.0 m); near Samrat (osm:node/603743681, gap 10.7 m); Sjöjungfru is the name:sv (name Merenneito); the basin osm:way/546837509 is 22 m2 ('little'); Samrat is amenity=restaurant; start 364 m
#   006 medium osm:node/5370296917 (poi, artwork): name Keidas; artwork_type=fountain; near Yrjönkäytävä (osm:way/26927434, gap 2.4 m); near Hotelli Torni (osm:way/123525580, gap 34.9 m); Hotelli Torni (osm:way/123525580) has building:levels 13 ('thirteen storeys'); 34.9 m = 'a minute's walk'; start 230 m
#   007 medium osm:node/5297701905 (poi, artwork): name De tre genierna; artwork_type=sculpture; near Kansallisarkisto (osm:relation/6066, gap 0.0 m); near Rauhankatu (osm:way/42264437, gap 13.8 m); De tre genierna is the name:sv (name Kolme Geniusta); the point lies on the Kansallisarkisto footprint; start 254 m
#   008 medium osm:node/5297701044 (poi, artwork): name Viisas hiiri; artwork_type=dwarf; next_to Kansallisarkisto (osm:relation/6066, gap 2.2 m); start 231 m
#   009 medium osm:way/581909993 (water, water): area 104 m2; inside Kaisaniemen kasvitieteellinen puutarha (osm:way/122869882, gap 0.0 m); near Kaisaniemen tenniskentät (osm:way/138172979, gap 24.7 m); area 90-115 m2; ponds inside the garden near the courts: osm:way/45571612 60 m2 (51.1 m), the target 104 m2 (24.7 m), osm:way/581909994 127 m2 (23.7 m, 3.0 m from the target: 'a bigger one right beside it'); start 225 m
#   010 hard   osm:way/45821364 (parking, surface): area 101 m2; near Svenska Social-och Kommunalhögskolan (osm:way/47709614, gap 30.8 m); area 80-130 m2; two parking areas within 80 m of the school: the target (101 m2, 30.8 m) and osm:way/39348081 (254 m2, 76.6 m); ratio 0.40 ('well under half'); start 213 m
#   011 hard   osm:way/33085001 (plaza, pedestrian): area 1697 m2; surface=sett; area 1500-1900 m2; at_corner_of Unioninkatu (osm:way/26431228, gap 8.6 m); at_corner_of Kirkkokatu (osm:way/75509961, gap 6.9 m); near Helsingin tuomiokirkko (osm:way/419479428, gap 12.2 m); start 207 m
#   012 hard   osm:way/29051068 (building, yes): area 1079 m2; levels 5; name Hallintorakennus; at_corner_of Fabianinkatu (osm:way/201293693, gap 6.4 m); at_corner_of Yliopistonkatu (osm:way/127809159, gap 6.8 m); start 422 m
#   013 hard   osm:node/5602413712 (tree, broadleaved): inside Kaisaniemen puisto (osm:relation/6627217, gap 0.0 m); trees by gap to Ystävyyspäivän muistokivi (osm:node/5299865126): 36.7 (target), 42.5, 47.6, 48.1 m; start 300 m
#   014 hard   osm:node/5299865126 (poi, memorial): name Vänskapsdagens minnesten; inside Kaisaniemen puisto (osm:relation/6627217, gap 0.0 m); near Vapaamuurarin hauta (osm:node/398501150, gap 31.9 m); Vänskapsdagens minnesten is the name:sv (name Ystävyyspäivän muistokivi); 31.9 m = 'about 30 m'; the grave's name:en is Freemason's Grave; start 302 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: helsinki-unseen-v9
episodes:
  - episodes/helsinki_centre-unseen-v9.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}

% Scenario rule file for blind_reveal_control.yaml: saw/3 only (redundant with co-presence).
saw(sally, reveal(box), 4).
saw(sally, reveal(basket), 4).

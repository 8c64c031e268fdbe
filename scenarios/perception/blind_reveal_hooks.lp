% Scenario rule file for blind_reveal.yaml: Sally is named by both saw/3 and blind/3 for the two
% reveals at step 4; blind wins when both name the same (A,E,T) (docs/semantics.md, Perception).
saw(sally, reveal(box), 4).
blind(sally, reveal(box), 4).
saw(sally, reveal(basket), 4).
blind(sally, reveal(basket), 4).

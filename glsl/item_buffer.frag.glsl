#version 450 core
flat in uint v_item;
layout(location = 0) out uint item_id;
void main() { item_id = v_item; }

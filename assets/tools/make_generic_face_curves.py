#!/usr/bin/env python3
# How assets/generic_face_curves.txt was made (provenance; the committed text file is the data the
# product uses, and build-generic never runs this). Python 3, no packages. Run from the repository
# root: python3 assets/tools/make_generic_face_curves.py > /dev/null writes
# assets/generic_face_curves.txt from assets/third_party/ict-face/. Each curve is a list of
# waypoints (landmarks and the named vertices below, picked by eye on the scan); between two
# waypoints, points evenly spaced on the straight segment are snapped to the nearest scan vertex.
import json, heapq, math
V=[];F=[]
for line in open('assets/third_party/ict-face/neutral_face.obj'):
    p=line.split()
    if not p: continue
    if p[0]=='v': V.append(tuple(map(float,p[1:4])))
    elif p[0]=='f': F.append([int(t.split('/')[0])-1 for t in p[1:]])
L=json.load(open('assets/third_party/ict-face/landmarks.json'))['landmarks_multi_pie68']
adj=[set() for _ in V]
edgecount={}
for f in F:
    for i in range(len(f)):
        a,b=f[i],f[(i+1)%len(f)]
        adj[a].add(b);adj[b].add(a)
        k=(min(a,b),max(a,b)); edgecount[k]=edgecount.get(k,0)+1
def d(a,b): return math.dist(V[a],V[b])
def path(a,b,w=None):
    dist={a:0};prev={};pq=[(0,a)]
    while pq:
        dd,u=heapq.heappop(pq)
        if u==b: break
        if dd>dist[u]: continue
        for v in adj[u]:
            c=d(u,v)*(w(v) if w else 1)
            nd=dd+c
            if nd<dist.get(v,1e18): dist[v]=nd;prev[v]=u;heapq.heappush(pq,(nd,v))
    p=[b]
    while p[-1]!=a: p.append(prev[p[-1]])
    return p[::-1]
# mirror map
idx={}
for i,p in enumerate(V): idx[(round(p[0],4),round(p[1],4),round(p[2],4))]=i
M=[idx.get((round(-p[0],4),round(p[1],4),round(p[2],4))) for p in V]
M=[m if m is not None else min(range(len(V)),key=lambda j:(V[j][0]+V[i][0])**2+(V[j][1]-V[i][1])**2+(V[j][2]-V[i][2])**2) for i,m in enumerate(M)]
lm=lambda k:L[k]
P=dict(FT=8253,T=1875,G=2012,NL=9,N2=1318,AL=4867,NB=4777)
assert M[P['FT']]==P['FT'] and M[P['G']]==P['G'] and M[P['NB']]==P['NB']
R=lambda n:M[P[n]]
# eye hole loops
bd=[k for k,c in edgecount.items() if c==1]
badj={}
for a,b in bd: badj.setdefault(a,[]).append(b); badj.setdefault(b,[]).append(a)
def loop_from(s):
    out=[s];prev=None;cur=s
    while True:
        nx=[n for n in badj[cur] if n!=prev]
        n=nx[0] if prev is not None else max(badj[cur],key=lambda n:V[n][1])  # first step upwards
        if n==s: break
        out.append(n);prev,cur=cur,n
    return out
def nearest_on(verts,target): return min(verts,key=lambda i:math.dist(V[i],V[target]))
eyeL=[l for l in badj if V[l][0]<0 and V[l][1]>2]; eyeR=[M[i] for i in eyeL]
EO_L=nearest_on(eyeL,lm(36)); EI_L=nearest_on(eyeL,lm(39))
EO_R=M[EO_L]; EI_R=M[EI_L]
print('EO_L',EO_L,V[EO_L],'EI_L',EI_L,V[EI_L])
def eye_loop(start,other):
    lp=loop_from(start)+[start]
    assert other in lp
    return lp
SP=0.7
def subsample(seg_paths,spacing=SP):
    out=[seg_paths[0][0]]
    for pth in seg_paths:
        acc=0;kept=[]
        for a,b in zip(pth,pth[1:]):
            acc+=d(a,b)
            if b==pth[-1]: break
            if acc>=spacing: kept.append(b);acc=0
        # drop last kept if too close to the waypoint
        if kept and math.dist(V[kept[-1]],V[pth[-1]])<0.4*spacing: kept.pop()
        out+=kept+[pth[-1]]
    return out
def nearest3(p):
    return min(range(len(V)),key=lambda i:(V[i][0]-p[0])**2+(V[i][1]-p[1])**2+(V[i][2]-p[2])**2)
def curve(way,spacing=SP):
    # chord sampling: points evenly spaced on the straight segment between waypoints, each snapped
    # to the nearest scan vertex (shortest edge paths staircase along the quad grid)
    out=[way[0]]
    for a,b in zip(way,way[1:]):
        n=max(1,round(d(a,b)/spacing))
        for k in range(1,n):
            t=k/n; v=nearest3(tuple(V[a][c]+(V[b][c]-V[a][c])*t for c in range(3)))
            if v!=out[-1] and v!=b: out.append(v)
        out.append(b)
    return out
def eye(start,other,spacing=0.45):
    lp=eye_loop(start,other)
    k=lp.index(other)
    return subsample([lp[:k+1],lp[k:]],spacing)
C={}
W={}
def add(i,name,way,spacing=SP):
    W[i]=(name,way); C[i]=(name,curve(way,spacing))
def near_xy(x,y):
    c=sorted(range(len(V)),key=lambda i:(V[i][0]-x)**2+(V[i][1]-y)**2)[:6]
    return max(c,key=lambda i:V[i][2])
tx,ty=V[P['T']][0],V[P['T']][1]; fy=V[P['FT']][1]
arc=[]
for k in range(1,6):
    th=math.pi/2*k/6
    arc.append(near_xy(tx*math.cos(th), ty+(fy-ty)*math.sin(th)))
fw=[P['T']]+arc+[P['FT']]+[M[v] for v in arc[::-1]]+[R('T')]
add(0,'forehead',fw,1.5)
add(1,'left-eyebrow',[lm(k) for k in range(17,22)],1.5)
add(2,'right-eyebrow',[lm(k) for k in range(22,27)],1.5)
C[3]=('left-eye',eye(EO_L,EI_L)); W[3]=('left-eye',['eye opening loop',EO_L,EI_L,EO_L])
C[4]=('right-eye',eye(EI_R,EO_R)); W[4]=('right-eye',['eye opening loop',EI_R,EO_R,EI_R])
add(5,'nose-top',[P['NL'],P['G'],R('NL')],1.0)
add(6,'nose-centre',[P['G'],lm(27),lm(28),lm(29),lm(30),P['NB']])
add(7,'nose-left',[P['NL'],P['N2'],P['AL']])
add(8,'nose-right',[R('NL'),R('N2'),R('AL')])
add(9,'nose-bottom',[P['AL'],P['NB'],R('AL')],0.9)
add(10,'philtrum',[lm(32),lm(50),lm(51),lm(52),lm(34)],0.4)
add(11,'philtrum-line',[lm(33),lm(51)],0.3)
add(12,'upper-lip',[lm(k) for k in (48,49,50,51,52,53,54)],1.0)
add(13,'lower-lip',[lm(k) for k in (48,59,58,57,56,55,54)],1.0)
add(14,'chin',[lm(k) for k in range(5,12)],1.5)
add(15,'jaw-line',[lm(57),lm(8)])
add(16,'forehead-line',[P['FT'],P['G']])
add(17,'right-nose-mouth-corner',[R('AL'),lm(54)])
add(18,'left-nose-mouth-corner',[P['AL'],lm(48)])
add(19,'mouth-right',[lm(54),lm(13)],1.2)
add(20,'mouth-left',[lm(48),lm(3)],1.2)
add(21,'right-eye-outer',[EO_R,lm(16)],1.2)
add(22,'right-eye-inner',[EI_R,R('N2')],0.4)
add(23,'right-eyebrow-inner',[lm(22),R('NL')],0.4)
add(24,'right-eyebrow-outer',[lm(26),R('T')],1.0)
add(25,'left-eyebrow-inner',[lm(21),P['NL']],0.4)
add(26,'left-eyebrow-outer',[lm(17),P['T']],1.0)
add(27,'left-eye-outer',[EO_L,lm(0)],1.2)
add(28,'left-eye-inner',[EI_L,P['N2']],0.4)
add(29,'left-nostril',[P['AL'],lm(31),lm(32)],0.4)
add(30,'right-nostril',[lm(34),lm(35),R('AL')],0.4)
add(31,'right-cheek',[R('T')]+[lm(k) for k in (16,15,14,13,12,11)],1.5)
add(32,'left-cheek',[P['T']]+[lm(k) for k in (0,1,2,3,4,5)],1.5)
add(33,'nose-bottom-line',[lm(32),lm(33),lm(34)],0.3)
# checks: symmetry of left/right pairs
pairs=[(1,2),(3,4),(7,8),(17,18),(19,20),(21,27),(22,28),(23,25),(24,26),(29,30),(31,32)]
for a,b in pairs: print(a,b,len(C[a][1]),len(C[b][1]))
for i in range(34):
    pts=C[i][1]
    assert all(x!=y for x,y in zip(pts,pts[1:]))
for i in range(34): print(i,C[i][0],len(C[i][1]))
names={}
for k in range(68): names.setdefault(L[k],'lm%d'%k)
for k,v in P.items(): names[v]=k+'_L' if V[v][0]<0 else k; names[M[v]]=k+'_R' if V[v][0]<0 else k
names[EO_L]='eyeOuter_L';names[EI_L]='eyeInner_L';names[EO_R]='eyeOuter_R';names[EI_R]='eyeInner_R'
def nm(v): return names.get(v,str(v)) if not isinstance(v,str) else v
hdr=["# MimicFace generic face segmentation: data points of the 34 curve features on the ICT Face Model",
"# Light neutral scan (assets/third_party/ict-face/neutral_face.obj; 0-based vertex indices).",
"# Line format: ID NAME POINT... (the curve's data points in order; a POINT is a vertex index, or lmN for",
"# the vertex of Multi-PIE landmark N in landmarks.json). Each curve runs through the waypoints in",
"# its 'via' comment; between two waypoints, points evenly spaced on the straight segment (every",
"# 0.3-1.5 cm) are snapped to the nearest scan vertex. The eye curves follow the scan's eye-opening",
"# boundary loops. Waypoints are data points, so curves meet exactly at shared corner vertices.",
"# Left/right as in a mirror (the document's convention): 'left' is the viewer's left, x < 0.",
"# lmN = Multi-PIE landmark N (landmarks.json); other named vertices (_L viewer's left, _R right):",
"#   "+", ".join(f"{names[v]}={v}" for v in sorted(set(list(P.values())+[M[x] for x in P.values()]+[EO_L,EI_L,EO_R,EI_R]),key=lambda v:names[v])),
"# (eyeOuter/eyeInner lie on the eye-opening boundary loops of the scan; the eye curves follow them.)"]
lmof={L[k]:k for k in range(68)}
tok=lambda v:'lm%d'%lmof[v] if v in lmof else str(v)
out=hdr[:]
for i in range(34):
    name,pts=C[i]
    out.append("# %d via %s" % (i," ".join(nm(x) for x in W[i][1])))
    out.append("%d %s %s" % (i,name," ".join(tok(x) for x in pts)))
open('assets/generic_face_curves.txt','w').write("\n".join(out)+"\n")

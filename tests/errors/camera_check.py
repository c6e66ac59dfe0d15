#!/usr/bin/env python3
# camera_check.py — lang tests: camera vectors against POV-Ray 3.7.  For each camera
# a tiny emissive sphere is rendered by the installed povray; the centroid of its
# pixels must match (within 0.5 px) the projection computed from the camera the
# parser built (parse_driver --dump).  Usage: camera_check.py PARSE_DRIVER WORKDIR
import zlib,struct,sys,os,subprocess,math
DRIVER=sys.argv[1]
os.chdir(sys.argv[2])
def readpng(fn):
    d=open(fn,'rb').read(); p=8; idat=b''
    while p<len(d):
        l,=struct.unpack('>I',d[p:p+4]); t=d[p+4:p+8]; c=d[p+8:p+8+l]; p+=12+l
        if t==b'IHDR': w,h,bd,ct=struct.unpack('>IIBB',c[:10])
        if t==b'IDAT': idat+=c
    raw=zlib.decompress(idat); ch={2:3,6:4,0:1,4:2}[ct]; bpp=ch*bd//8; st=w*bpp
    rows=[];prev=bytearray(st);i=0
    for y in range(h):
        f=raw[i];i+=1; r=bytearray(raw[i:i+st]); i+=st
        for x in range(st):
            a=r[x-bpp] if x>=bpp else 0; b=prev[x]; c=prev[x-bpp] if x>=bpp else 0
            if f==1: r[x]=(r[x]+a)&255
            elif f==2: r[x]=(r[x]+b)&255
            elif f==3: r[x]=(r[x]+(a+b)//2)&255
            elif f==4:
                pp=a+b-c; pa=abs(pp-a); pb=abs(pp-b); pc=abs(pp-c)
                r[x]=(r[x]+(a if pa<=pb and pa<=pc else b if pb<=pc else c))&255
        rows.append(bytes(r)); prev=r
    def px(x,y):
        r=rows[y]
        if bd==8: return tuple(r[(x*ch+k)] for k in range(ch))
        return tuple(struct.unpack('>H',r[(x*ch+k)*2:(x*ch+k)*2+2])[0] for k in range(ch))
    return w,h,px
W,H=200,150
def solve3(cols, b):
    # columns a,b,c ; solve [a b c] x = b via Cramer
    def det(m): return (m[0][0]*(m[1][1]*m[2][2]-m[1][2]*m[2][1]) - m[0][1]*(m[1][0]*m[2][2]-m[1][2]*m[2][0]) + m[0][2]*(m[1][0]*m[2][1]-m[1][1]*m[2][0]))
    M=[[cols[j][i] for j in range(3)] for i in range(3)]
    D=det(M); r=[]
    for k in range(3):
        Mk=[[ (b[i] if j==k else M[i][j]) for j in range(3)] for i in range(3)]
        r.append(det(Mk)/D)
    return r
FAILS=[]
def run(cam, P):
    scene='#version 3.7;\nglobal_settings{assumed_gamma 1}\n%s\nsphere{<%g,%g,%g>,0.04 pigment{rgb 1} finish{ambient 0 diffuse 0 emission 1}}\n'%((cam,)+tuple(P))
    open('cam.pov','w').write(scene)
    subprocess.run(['povray','-D','-GA','+W%d'%W,'+H%d'%H,'+Ocam.png','cam.pov'],capture_output=True)
    w,h,px=readpng('cam.png'); sx=sy=n=0
    for y in range(h):
        for x in range(w):
            v=px(x,y)[0]
            if v>0: sx+=x*v; sy+=y*v; n+=v
    pov=(sx/n, sy/n) if n else None
    out=subprocess.run([DRIVER,'--dump','cam.pov'],capture_output=True,text=True)
    if out.returncode: print(out.stderr); FAILS.append(cam); return
    d={}
    for line in out.stdout.splitlines():
        ws=line.split()
        if ws[0]=='camera':
            if ws[1]=='0' or ws[1]=='1': d['loc']=[float(x) for x in ws[3:6]]
            else: d[ws[1]]=[float(x) for x in ws[2:5]]
    rel=[a-b for a,b in zip(P,d['loc'])]
    s,a,b=solve3([d['dir'],d['right'],d['up']],rel)
    sxn=a/s; syn=b/s
    mine=((sxn+0.5)*W-0.5,(0.5-syn)*H-0.5)
    ok = pov and abs(pov[0]-mine[0])<0.5 and abs(pov[1]-mine[1])<0.5
    ok or FAILS.append(cam)
    print('OK ' if ok else 'BAD', cam, 'pov=(%.2f,%.2f)'%pov if pov else 'pov=none', 'mine=(%.2f,%.2f)'%mine)
cams=[
 ('camera { rotate y*20 location <0,3,-4> look_at 0 }',[0.5,0.2,0.3]),
 ('camera { translate x location <0,3,-4> look_at 0 }',[0.5,0.2,0.3]),
 ('camera { angle 60 direction 3*z location <0,0,-4> }',[0.5,0.2,0.3]),
 ('camera { location <0, 2, -5> look_at <0, 1, 0> angle 50 }',[0.7,1.3,0.2]),
 ('camera { location <1,2,-6> look_at <0.5,0,0> angle 70 right 2*x }',[0.9,0.3,0.5]),
 ('camera { location <1,2,-6> right 2*x look_at <0.5,0,0> angle 70 }',[0.9,0.3,0.5]),
 ('camera { angle 70 location <1,2,-6> look_at <0.5,0,0> }',[0.9,0.3,0.5]),
 ('camera { location <0,0,-5> look_at 0 angle 60 sky <0.3,1,0> }',[0.5,0.8,0]),
 ('camera { location <0,0,-5> sky <0.3,1,0> look_at 0 angle 60 }',[0.5,0.8,0]),
 ('camera { location <0,0,-5> direction 2*z right x up y look_at <1,0,0> }',[1.2,0.3,0]),
 ('camera { location <0,0,-5> right -1.33*x look_at <0.2,0,0> }',[1.0,0.4,0]),
 ('camera { location <0,3,-4> look_at 0 rotate y*20 }',[0.5,0.2,0.3]),
 ('camera { location <0,3,-4> look_at 0 angle 40 translate <1,0,0> }',[1.3,0.2,0.3]),
 ('camera { location <0,1,-4> up 2*y right 2.66*x look_at <0,1,0> }',[0.8,1.5,0]),
 ('camera { }',[0.3,0.2,3]),
 ('camera { location <0,0,-3> angle 90 }',[0.6,0.2,0]),
]
for c,p in cams: run(c,p)
print(len(cams)-len(FAILS), "of", len(cams), "cameras match POV-Ray"); sys.exit(1 if FAILS else 0)
